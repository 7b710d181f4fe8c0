#pragma once
// The instrument tie, as a program in the place of two hands: for each throw the
// working hand takes the long (needle) end and winds it around the jaws of the
// other instrument (once for a single throw, twice for a surgeon's), that
// instrument reaches for the short end, opens, takes it and draws it back
// through the loop, which slides off its tips; both hands pull apart to
// tighten, let go and lift away. The next throw winds the other way (square
// knot) or the same way (granny), as its definition says.
//
// It only emits poses and jaw openings. It aims from what it sees at the start
// of each throw and again before reaching for the short end: the thread's nodes
// and the stitch (the scene's pre-pierced points, else the thread's midpoint).
// Everything else is real physics: the wraps hold on the jaws' capsules and on
// the thread itself, the loop slides off the jaws, the knot tightens by contact.
#include <simcore/runtime/autopilot.h>
#include <simcore/tracker/script_def.h>

#include <string>
#include <vector>

namespace simcore {

struct KnotThrowDef {
    int wraps = 1;    // turns of the long end around the jaws: 1 single throw, 2 surgeon's (double) throw
    int winding = 1;  // +1 / -1: sense of the turns about the axis from the stitch toward the short end
};

struct KnotTyingDef {
    std::string suture = "suture";            // the thread object of the scene
    std::vector<KnotThrowDef> throws{{2, 1}, {1, -1}, {1, 1}};  // in tying order (default: square, surgeon's first)
    Instrument wrapHand = Instrument::Left;   // the instrument wound around, which takes the short end
    double longGrasp_mm = 6.0;                // long end taken this far along the thread from its exit, mm
    double shortGrasp_mm = 0.15;              // short end taken this far from its free end, mm
    double wrapHeight_mm = 1.6;               // jaws (level) this far above the stitch while the thread is wound, mm
    double wrapOffset_mm = 0.0;               // centre of the turns this far past the long end's hole, away from the stitch, mm
    double wrapBack_mm = 1.6;                 // turns this far behind the jaw tips, along the jaws, mm
    // Radius of the working hand's circle about the jaws, mm. 0.8: the winding holds in
    // both senses under the chain projection before and after session 10's change to its
    // fallback; at 1.0 the negative-sense turn slid off the jaws after it (docs/suture.md).
    double wrapRadius_mm = 0.8;
    double pitch_deg = 35.0;                  // jaws tipped down toward the short end (reach the mat, keep the loop up), degrees
    double reachOpening = 0.6;                // jaw opening when reaching for the short end (0..1)
    double drawBack_mm = 1.2;                 // the short end drawn back past where the turns were, mm
    double slack_mm = 2.0;                    // thread left between the straight path hand-holes-jaws and its length when tight, mm
    double pullHeight_mm = 0.4;               // hands above the stitch when the throw is tight, mm
    double approachHeight_mm = 0.8;           // working hand pauses this far above the long end, mm
    double liftAway_mm = 2.0;                 // both hands rise this far after letting go, mm
    // Durations, s.
    double move_s = 0.6;      // to the winding pose / above the long end
    double descend_s = 0.3;   // down to the long end
    double jaw_s = 0.2;       // closing or opening jaws
    double lift_s = 0.5;      // long end to the start of the circle
    double wrap_s = 0.8;      // one turn
    double reach_s = 0.6;     // jaws to the short end
    double draw_s = 0.8;      // short end back through the loop
    double tighten_s = 0.8;   // hands apart
    double away_s = 0.4;      // lift away after letting go
    double settle_s = 1.0;    // hands still after the last throw
    double sampleRate_hz = 200.0;  // samples per instrument per second, Hz
};
// Throws DefinitionError naming the field.
void validate(const KnotTyingDef& def);
// The duration of one throw with this many wraps, s.
double throwDuration_s(const KnotTyingDef& def, int wraps);

class KnotTyingAutopilot final : public Autopilot {
public:
    explicit KnotTyingAutopilot(const KnotTyingDef& def);
    void samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out) override;
    double end_s() const override;
    void reset() override;

    // Start time of throw k (k == throw count: the settle after the last), s.
    double throwStart_s(int k) const;
    // Time at which both hands have let go of throw k, s.
    double releasedAt_s(int k) const;

private:
    void planThrow(const Simulation& sim, int k, double t0, bool descent);
    void planReach(const Simulation& sim, int k, double t0);
    void cutAt(double t0);
    KnotTyingDef def_;
    InstrumentScript wrap_, work_;  // the wound instrument, the working hand
    std::uint64_t emitted_ = 0;     // samples emitted so far (sample n is at n / rate)
    int nextPlan_ = 0;              // 3k: throw k's start, 3k+1: its descent to the long end, 3k+2: its reach
    // What the throw being tied saw at its start.
    struct Aim {
        Vec3 stitch = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY();  // stitch point; unit toward the short end (horizontal); sideways
        int longNode = 0, shortNode = 0;  // grasped nodes (thread node indices from the needle tip)
        Vec3 shortExit = Vec3::Zero(), longExit = Vec3::Zero();  // where the short / long end leave the tissue, mm
        Vec3 wrapCentre = Vec3::Zero();        // centre of the turns at the end of winding, mm
        Vec3 side = Vec3::UnitY();             // horizontal direction the wound jaws point
        Quat wrapQ = Quat::Identity();         // wound instrument's orientation
    } aim_;
};

}  // namespace simcore
