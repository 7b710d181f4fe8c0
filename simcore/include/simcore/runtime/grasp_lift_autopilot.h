#pragma once
// The handling autopilot: one hand takes a bite of a vessel's wall near its cut
// end, lifts it, holds, lets go and withdraws. It aims at where the wall really
// is (the highest node at the chosen distance from the cut, read from the state
// when the approach starts and again before the descent), so it still succeeds
// when the vessel lies elsewhere than the scene file says.
#include <simcore/runtime/autopilot.h>
#include <simcore/tracker/script_def.h>

#include <string>

namespace simcore {

struct GraspLiftDef {
    std::string vessel = "vessel_a";     // object to take hold of
    Instrument hand = Instrument::Left;  // the hand whose instrument does it
    double fromCut_mm = 1.0;             // bite this far back from the cut end, along the axis, mm
    double bite_mm = 0.05;               // closed tip this far below the wall's top, mm
    double approachHeight_mm = 1.0;      // pause this far above the bite before descending, mm
    double lift_mm = 0.5;                // lift of the held wall, mm
    double approach_s = 1.5;             // rest pose to above the bite, s
    double descend_s = 1.0;              // down to the bite, s
    double jaw_s = 0.4;                  // closing and opening the jaws, s
    double lift_s = 1.0;                 // raising the bite by lift_mm, s
    double hold_s = 1.0;                 // holding it up, s
    double withdraw_s = 1.5;             // back to the rest pose, s
    double sampleRate_hz = 100.0;        // samples per second, Hz
};
// Throws DefinitionError naming the field.
void validate(const GraspLiftDef& def);

class GraspLiftAutopilot final : public Autopilot {
public:
    explicit GraspLiftAutopilot(const GraspLiftDef& def);
    void samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out) override;
    double end_s() const override;
    void reset() override;

private:
    void plan(const Simulation& sim, bool descent);
    GraspLiftDef def_;
    InstrumentScript script_;
    std::uint64_t emitted_ = 0;  // samples emitted so far (sample n is at n / rate)
    bool planned_ = false, aimed_ = false;
};

}  // namespace simcore
