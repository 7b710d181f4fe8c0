#pragma once
// What the thread does at the stitches, as events: it slides through the
// holes it pierced, and its knots form, tighten and slip. Watched at step
// boundaries from the suture stage's pierces and the stitch log, so the events
// are a function of the state and replay identically.
#include "suture_stage.h"

#include <simcore/metrics/stitch_log.h>
#include <simcore/suture/knot.h>

#include <map>
#include <vector>

namespace simcore {

class TissueStage;

struct ThreadWatchDef {
    double slideStill_s = 0.05;      // a slide ends when the thread has not moved through its hole for this long, s
    double slideMinimum_mm = 0.1;    // shorter slides (jitter of the contact) are no event, mm
    double knotCheckInterval_s = 0.1;// knots are recognised this often, s of simulated time
    double knotReach_mm = 5.0;       // thread either side of a stitch's two pierces its knot can use, mm
    double slipTolerance_mm = 0.2;   // a knot whose loop grows by more than this after it was tightest slipped, mm
};

// The knot of a counted stitch, recognised on the thread around its two pierces.
KnotResult stitchKnot(const Stitch& stitch, const std::vector<SutureStage::Pierce>& pierces, const Suture& thread,
                      const TissueStage& tissue, double reach_mm);

class ThreadWatch {
public:
    explicit ThreadWatch(const ThreadWatchDef& def = {}) : def_(def) {}
    void reset();
    // Once per boundary, after the stitch log has seen this step's events.
    void observe(double t, const SutureStage& suture, const TissueStage& tissue, const StitchLog& stitches,
                 std::vector<SimEvent>& out);

private:
    struct Slide {
        double lastS = 0.0;
        double startS = 0.0;
        double start_t = 0.0;
        double lastMove_t = 0.0;
        bool moving = false;
    };
    struct KnotSeen {
        std::string label = "none";
        int throws = 0;
        KnotMonitor monitor;
        bool slipReported = false;
    };
    ThreadWatchDef def_;
    std::vector<Slide> slides_;  // per pierce, in pierce order
    std::map<int, KnotSeen> knots_;  // per counted stitch
    double nextKnotCheck_t = 0.0;
};

}  // namespace simcore
