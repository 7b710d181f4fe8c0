#pragma once
// The needle-driving half of the expert's interrupted stitch on two vessel ends
// (docs/runtime.md, "Autopilots: stitch"): for each stitch the needle holder
// brings the needle tip perpendicularly onto vessel A's outer wall at the bite,
// drives it along its own arc into the lumen, carries the tip across the gap
// into B's lumen and drives it out through B's wall at the same bite; the other
// hand's forceps takes the emerging needle, draws it out along its arc and pulls
// the thread through until a short tail is left at A, then holds still: the
// "ready to tie" pose. It aims at the vessels' and the needle's current state
// (vessel end frames from the nodes, needle pose from the thread's polygon), so
// it follows vessel ends that lie elsewhere than the scene file says.
//
// The novices are the same program with one parameter wrong: entryError_deg
// (oblique entry), biteWalls (too big a bite), backWall (the tip is driven on
// through A's far wall before it crosses the gap), breakThread (after the last
// pull the free needle holder takes the thread behind the swage and the two
// hands pull that span apart until it breaks).
#include <simcore/runtime/autopilot.h>
#include <simcore/tracker/script_def.h>

#include <array>
#include <string>
#include <vector>

namespace simcore {

struct StitchDef {
    std::string vesselA = "vessel_a";       // pierced outside-in first
    std::string vesselB = "vessel_b";       // pierced inside-out second
    Instrument driver = Instrument::Right;  // hand whose needle holder holds the needle at the start
    Instrument catcher = Instrument::Left;  // hand whose forceps takes the needle as it emerges from B
    // Stitch positions around the vessels, in order: angle of the stitch's radial
    // direction from the top (+z), positive toward +y, deg. The far (lower) side
    // cannot be reached without turning the vessels, so the default is three
    // stitches evenly spaced over the upper half-circumference.
    std::vector<double> angles_deg{-60.0, 0.0, 60.0};
    double biteWalls = 2.5;            // entry distance from each cut plane, in wall thicknesses of vessel A (dimensionless)
    double entryError_deg = 0.0;       // tilt of the needle's path at A's entry from the surface normal, toward the cut, deg
    bool backWall = false;             // drive the tip on through A's far wall before crossing the gap (the novice's catch)
    bool breakThread = false;          // after the last stitch's pull, break the thread between the two hands (the novice's break)
    double breakGrasp_mm = 4.0;        // break: arc of thread behind the swage where the needle holder takes it, mm
    double breakReach_mm = 0.6;        // break: the holder's closed tip lies this far beyond the thread, mm
    // break: how far the two hands move apart once the holder has the thread, mm.
    // 10-0 nylon breaks at 25 % stretch (SutureDef::breakingTension_uN over
    // axialStiffness_uN): 1 mm on the default 4 mm span, the rest takes up slack.
    double breakPull_mm = 5.0;
    double lumenDepth_mm = 0.1;        // radial depth the tip reaches past a lumen face before it turns, mm
    double wallClearance_mm = 0.3;     // back-wall path: how far below A's far outer surface the tip goes, mm
    double approachArc_mm = 0.5;       // the approach ends with this length of the entry arc above the wall, mm
    double clearance_mm = 1.5;         // height of the free approach above the entry point, mm
    // Arc of needle driven out of B's outer wall before the hand-over, mm. More
    // would bring the holder's jaws (at the needle's middle) against B's far wall.
    double emerge_mm = 0.6;
    // The forceps takes the needle this far behind its tip (arc), mm. Its jaws,
    // 0.5 mm wide across the wire, need the wire well out of B: 0.15 of the
    // 0.6 mm emerged leaves their edge about 0.15 mm above the wall.
    double catchFromTip_mm = 0.15;
    double catchReach_mm = 0.1;        // the forceps' closed tips reach this far past the needle along its axis, mm
    double swageClearance_mm = 0.5;    // the needle is drawn out along its arc until its swage is this far past B, mm
    double tail_mm = 3.0;              // thread left behind A's entry hole when the pull stops, mm
    double maxPull_mm = 40.0;          // the pull stops after this distance even if the tail is longer, mm
    double safeRadius_mm = 3.5;        // tools going around the vessels keep their tips this far from the axis, mm
    double waitOut_mm = 2.0;           // the idle forceps waits this much further out from the vessels' line than its rest pose, mm
    double waitAlong_mm = 6.0;         // and this far from it along the line toward B (out of the holder's shaft's sweep), mm
    double moveSpeed_mm_per_s = 4.0;   // free tool moves, mm/s
    double driveSpeed_mm_per_s = 0.6;  // needle tip speed in and near tissue, mm/s
    double turnSpeed_deg_per_s = 120;  // needle rotation while its tip crosses the lumen and the gap, deg/s
    double extractSpeed_mm_per_s = 2.0;// needle tip speed while the forceps draws it out along its arc, mm/s
    double pullSpeed_mm_per_s = 6.0;   // thread pull, mm/s
    double jaw_s = 0.3;                // closing or opening a jaw, s
    double readyHold_s = 0.5;          // time held at the ready-to-tie pose at least, s
    // Time slot of one stitch: stitch k starts at k * stitch_s and waits at the
    // ready-to-tie pose until its slot ends, so the run's length is known before
    // it starts (the loop needs it) and a composing autopilot knows when each ends, s.
    double stitch_s = 30.0;
    double sampleRate_hz = 1000.0;     // samples per second and hand, Hz
};
// Throws DefinitionError naming the field.
void validate(const StitchDef& def);

class StitchAutopilot final : public Autopilot {
public:
    enum class Phase : std::uint8_t { HandBack, Approach, Drive, Catch, Extract, Pull, Ready, Done, Break };
    explicit StitchAutopilot(const StitchDef& def);
    void samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out) override;
    double end_s() const override;
    void reset() override;

    const StitchDef& def() const { return def_; }
    // Where the planner is: the current stitch (0-based) and phase, and when each
    // stitch's phases started (s), for tests and the composing lesson autopilot.
    int stitch() const { return stitch_; }
    Phase phase() const { return phase_; }
    struct PhaseStart {
        int stitch;
        Phase phase;
        double t_s;
    };
    const std::vector<PhaseStart>& history() const { return history_; }

private:
    void startPhase(double t, const Simulation& sim);
    void checkPull(double t, const Simulation& sim);

    StitchDef def_;
    std::array<InstrumentScript, kInstrumentCount> scripts_;
    std::uint64_t emitted_ = 0;
    int stitch_ = 0;
    Phase phase_ = Phase::Approach;
    double phaseEnd_ = 0.0;
    bool started_ = false;
    std::vector<PhaseStart> history_;
    // The needle in the tool frame of each hand while it holds it.
    std::array<Pose, kInstrumentCount> needleInTool_{};
    // Holes the pull criterion measures from (this stitch's entry into A, the
    // previous stitch's exit from B), mm, and when this stitch started, s.
    Vec3 entryA_ = Vec3::Zero(), exitB_ = Vec3::Zero(), exitBPrev_ = Vec3::Zero();
    double stitchStart_ = 0.0;
    Vec3 pullDir_ = Vec3::UnitZ();
    double pullStart_ = 0.0;
};

}  // namespace simcore
