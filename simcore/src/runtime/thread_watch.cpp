#include "thread_watch.h"

#include "tissue_stage.h"

#include <algorithm>
#include <cmath>

namespace simcore {

namespace {

int nodeAt(const std::vector<double>& rest, double s)
{
    double arc = 0.0;
    for (std::size_t i = 0; i < rest.size(); ++i) {
        if (arc + rest[i] > s) return static_cast<int>(i);
        arc += rest[i];
    }
    return static_cast<int>(rest.size());
}

const SutureStage::Pierce* findPierce(const std::vector<SutureStage::Pierce>& pierces, const TissueStage& tissue, double t,
                                      const std::string& vessel, bool entering)
{
    for (const auto& p : pierces)
        if (p.t == t && p.entering == entering && p.active && tissue.vesselName(p.vessel) == vessel) return &p;
    return nullptr;
}

}  // namespace

KnotResult stitchKnot(const Stitch& st, const std::vector<SutureStage::Pierce>& pierces, const Suture& thread,
                      const TissueStage& tissue, double reach_mm)
{
    KnotResult none;
    if (!st.complete) return none;
    // The first pass went in at the first vessel, the last came out of the second.
    const auto* a = findPierce(pierces, tissue, st.passes.front().entry_s, st.passes.front().vessel, true);
    const auto* b = findPierce(pierces, tissue, st.passes.back().exit_s, st.passes.back().vessel, false);
    if (!a || !b || a->piece != b->piece) return none;
    const auto& x = thread.positions(a->piece);
    const auto& rest = thread.restLengths(a->piece);
    const int i0 = std::max(0, nodeAt(rest, std::min(a->s, b->s) - reach_mm));
    const int i1 = std::min(static_cast<int>(x.size()) - 1, nodeAt(rest, std::max(a->s, b->s) + reach_mm) + 1);
    const std::vector<Vec3> local(x.begin() + i0, x.begin() + i1 + 1);
    // The microscope looks down; the knot type does not depend on the view.
    KnotResult r = recogniseKnot(local, Vec3::UnitZ());
    if (!r.recognised) r.label = "none";
    return r;
}

void ThreadWatch::reset()
{
    slides_.clear();
    knots_.clear();
    nextKnotCheck_t = 0.0;
}

void ThreadWatch::observe(double t, const SutureStage& suture, const TissueStage& tissue, const StitchLog& stitches,
                          std::vector<SimEvent>& out)
{
    const std::vector<SutureStage::Pierce> pierces = suture.pierces();
    for (std::size_t k = 0; k < pierces.size(); ++k) {
        const auto& p = pierces[k];
        if (k >= slides_.size()) slides_.push_back({p.s, p.s, t, t, false});
        Slide& sl = slides_[k];
        if (!p.active) continue;
        if (std::abs(p.s - sl.lastS) > 1e-6) {
            if (!sl.moving) {
                sl.moving = true;
                sl.startS = sl.lastS;
                sl.start_t = t;
            }
            sl.lastMove_t = t;
        } else if (sl.moving && t - sl.lastMove_t >= def_.slideStill_s) {
            sl.moving = false;
            const double slid = p.s - sl.startS;
            if (std::abs(slid) >= def_.slideMinimum_mm)
                out.push_back(SimEvent{t, "thread_slide", {}}
                                  .with("object", tissue.vesselName(p.vessel))
                                  .with("slid_mm", slid)
                                  .with("arc_mm", p.s)
                                  .with("duration_s", sl.lastMove_t - sl.start_t));
        }
        sl.lastS = p.s;
    }

    if (t + 1e-12 < nextKnotCheck_t) return;
    nextKnotCheck_t = t + def_.knotCheckInterval_s;
    int index = 0;
    for (const Stitch& st : stitches.stitches()) {
        if (!st.complete) continue;
        const KnotResult r = stitchKnot(st, pierces, suture.suture(), tissue, def_.knotReach_mm);
        auto [it, fresh] = knots_.try_emplace(index, KnotSeen{"none", 0, KnotMonitor(def_.slipTolerance_mm), false});
        KnotSeen& seen = it->second;
        if (r.label != "none" && (r.label != seen.label || r.throws != seen.throws))
            out.push_back(SimEvent{t, "knot_formed", {}}
                              .with("stitch", double(index))
                              .with("knot", r.label)
                              .with("throws", double(r.throws))
                              .with("loop_mm", r.loopLength_mm));
        seen.label = r.label;
        seen.throws = r.throws;
        if (seen.monitor.update(r) && !seen.slipReported) {
            seen.slipReported = true;
            out.push_back(SimEvent{t, "knot_slipped", {}}.with("stitch", double(index)).with("loop_mm", r.loopLength_mm));
        }
        ++index;
    }
}

}  // namespace simcore
