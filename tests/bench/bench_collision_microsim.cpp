// The microsim engine (sphere trees) and the brute-force engine of the collision benchmark.
#include "bench_collision_engine.h"

#include <simcore/collision/brute_force.h>
#include <simcore/collision/queries.h>

namespace microsim::bench::collision {

using namespace simcore;

const char* phaseName(int phase)
{
    static const char* names[PhaseCount] = {"refit", "grasp", "pierce", "swept", "thread-self",
                                            "thread-vessel", "thread-jaw", "prodding", "closest"};
    return names[phase];
}

namespace {

double vesselMargin_mm = 0.0;  // --vessel-margin

// Leaf sizes tuned on this scene: vessel faces are small and many, so big leaves
// halve the refit for little query cost; thread segments are long and thin, so
// one per leaf keeps their spheres tight.
// Exact partial refits by default: lazy ones (--vessel-margin 0.01) refit a third
// fewer instructions but the looser spheres cost the queries as much again here.
SphereTreeDef vesselTreeDef()
{
    SphereTreeDef d;
    d.leafSize = 8;
    d.refitMargin_mm = vesselMargin_mm;
    return d;
}

SphereTreeDef threadTreeDef()
{
    SphereTreeDef d;
    d.leafSize = 1;
    return d;
}

// Tool faces are few and long (3 mm jaw boxes): one per leaf, so that the exact
// face distance prunes the descent (queries.cpp, leafReaches).
SphereTreeDef toolTreeDef()
{
    SphereTreeDef d;
    d.leafSize = 1;
    return d;
}

class MicrosimEngine final : public Engine {
public:
    explicit MicrosimEngine(const Scene& s)
        : vesselA_(trianglePrimitives(s.vesselTriangles), s.posA, vesselTreeDef()), vesselB_(trianglePrimitives(s.vesselTriangles), s.posB, vesselTreeDef()),
          thread_(polylineCapsules(static_cast<int>(s.thread.size()), Scene::threadRadius), s.thread, threadTreeDef()),
          forceps0_(trianglePrimitives(s.forcepsTriangles), s.forceps[0], toolTreeDef()),
          forceps1_(trianglePrimitives(s.forcepsTriangles), s.forceps[1], toolTreeDef())
    {
    }
    const char* name() const override { return "microsim"; }

    long run(int phase, const Scene& s, double& closest) override
    {
        const SphereTree* vessels[2] = {&vesselA_, &vesselB_};
        const std::span<const Vec3> vpos[2] = {s.posA, s.posB};
        const std::span<const Vec3> vprev[2] = {s.prevA, s.prevB};
        const SphereTree* forceps[2] = {&forceps0_, &forceps1_};
        long n = 0;
        switch (phase) {
        case Refit:
            // Vessels: only the nodes the step moved (the thread slides and the tools
            // move rigidly, so all their nodes move).
            vesselA_.update(s.posA, s.movedA);
            vesselB_.update(s.posB, s.movedB);
            motion_[0] = maxDisplacement(s.prevA, s.posA, s.movedA);
            motion_[1] = maxDisplacement(s.prevB, s.posB, s.movedB);
            thread_.update(s.thread);
            forceps0_.update(s.forceps[0]);
            forceps1_.update(s.forceps[1]);
            return 0;
        case Grasp:
            sphereHits_.clear();
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) querySphere(*vessels[v], vpos[v], {s.tip[f], Scene::graspRadius}, sphereHits_);
            return static_cast<long>(sphereHits_.size());
        case Pierce:
            segmentHits_.clear();
            for (std::size_t i = 0; i + 1 < s.needle.size(); ++i)
                for (int v = 0; v < 2; ++v) querySegment(*vessels[v], vpos[v], s.needle[i + 1], s.needle[i], segmentHits_);
            return static_cast<long>(segmentHits_.size());
        case Swept:
            sweptHits_.clear();
            for (std::size_t i = 0; i + 1 < s.needle.size(); ++i)
                for (int v = 0; v < 2; ++v)
                    querySweptSegment(*vessels[v], vprev[v], vpos[v], motion_[v], s.prevNeedle[i + 1], s.prevNeedle[i],
                                      s.needle[i + 1], s.needle[i], sweptHits_);
            return static_cast<long>(sweptHits_.size());
        case ThreadSelf:
            pairHits_.clear();
            querySelf(thread_, s.thread, pairHits_);
            return static_cast<long>(pairHits_.size());
        case ThreadVessel:
            pairHits_.clear();
            for (int v = 0; v < 2; ++v) queryPairs(thread_, s.thread, *vessels[v], vpos[v], pairHits_);
            return static_cast<long>(pairHits_.size());
        case ThreadJaw:
            pairHits_.clear();
            for (int f = 0; f < 2; ++f) queryPairs(thread_, s.thread, *forceps[f], s.forceps[f], pairHits_);
            return static_cast<long>(pairHits_.size());
        case Prodding:
            pairHits_.clear();
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) queryPairs(*forceps[f], s.forceps[f], *vessels[v], vpos[v], pairHits_);
            return static_cast<long>(pairHits_.size());
        case Closest:
            closest = 0;
            for (int v = 0; v < 2; ++v) {
                const ClosestHit h = closestPrimitive(*vessels[v], vpos[v], s.needle[0]);
                n += h.found;
                closest += h.distance;
            }
            return n;
        }
        return 0;
    }

    bool band(int phase, const Scene& s, long& lo, long& hi) override
    {
        if (phase != Grasp && phase != ThreadSelf && phase != ThreadVessel && phase != ThreadJaw && phase != Prodding) return false;
        std::vector<PairHit> exact = pairHits_;
        lo = 0;
        if (phase == Prodding) {
            // Triangles have no depth to rank by: a grasp holds wall nodes exactly on
            // the jaw faces, so pairs that only touch are common. A tolerant engine may
            // count those too: [the exact pairs, the pairs within kBand].
            lo = static_cast<long>(exact.size());
            if (!grownForceps_)
                grownForceps_ = std::make_unique<SphereTree>(trianglePrimitives(s.forcepsTriangles, kBand), s.forceps[0], toolTreeDef());
            std::vector<PairHit> grown;
            const SphereTree* vessels[2] = {&vesselA_, &vesselB_};
            const std::span<const Vec3> vpos[2] = {s.posA, s.posB};
            for (int f = 0; f < 2; ++f) {
                grownForceps_->refit(s.forceps[f]);
                for (int v = 0; v < 2; ++v) queryPairs(*grownForceps_, s.forceps[f], *vessels[v], vpos[v], grown);
            }
            hi = static_cast<long>(grown.size());
            return true;
        }
        if (phase == Grasp) {
            for (const auto& h : sphereHits_) lo += h.depth > kBand;
            std::vector<PrimitiveHit> grown;
            const SphereTree* vessels[2] = {&vesselA_, &vesselB_};
            const std::span<const Vec3> vpos[2] = {s.posA, s.posB};
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) querySphere(*vessels[v], vpos[v], {s.tip[f], Scene::graspRadius + kBand}, grown);
            hi = static_cast<long>(grown.size());
            return true;
        }
        for (const auto& h : exact) lo += h.depth > (phase == ThreadSelf ? 2 : 1) * kBand;
        if (!grownThread_) {
            grownThread_ = std::make_unique<SphereTree>(
                polylineCapsules(static_cast<int>(s.thread.size()), Scene::threadRadius + kBand), s.thread, threadTreeDef());
        }
        grownThread_->refit(s.thread);
        std::vector<PairHit> grown;
        if (phase == ThreadSelf) querySelf(*grownThread_, s.thread, grown);
        else if (phase == ThreadVessel) {
            queryPairs(*grownThread_, s.thread, vesselA_, s.posA, grown);
            queryPairs(*grownThread_, s.thread, vesselB_, s.posB, grown);
        } else {
            queryPairs(*grownThread_, s.thread, forceps0_, s.forceps[0], grown);
            queryPairs(*grownThread_, s.thread, forceps1_, s.forceps[1], grown);
        }
        hi = static_cast<long>(grown.size());
        return true;
    }

private:
    SphereTree vesselA_, vesselB_, thread_, forceps0_, forceps1_;
    std::unique_ptr<SphereTree> grownThread_, grownForceps_;
    double motion_[2] = {0, 0};  // mm, each vessel's largest node displacement this step
    std::vector<PrimitiveHit> sphereHits_;
    std::vector<SegmentHit> segmentHits_;
    std::vector<SweptHit> sweptHits_;
    std::vector<PairHit> pairHits_;
};

class BruteForceEngine final : public Engine {
public:
    explicit BruteForceEngine(const Scene& s)
        : vessel_(trianglePrimitives(s.vesselTriangles)),
          thread_(polylineCapsules(static_cast<int>(s.thread.size()), Scene::threadRadius)),
          forceps_(trianglePrimitives(s.forcepsTriangles))
    {
    }
    const char* name() const override { return "brute-force"; }

    long run(int phase, const Scene& s, double& closest) override
    {
        const std::span<const Vec3> vpos[2] = {s.posA, s.posB};
        const std::span<const Vec3> vprev[2] = {s.prevA, s.prevB};
        long n = 0;
        switch (phase) {
        case Refit: return 0;  // nothing to maintain
        case Grasp:
            sphereHits_.clear();
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) brute::querySphere(vessel_, vpos[v], {s.tip[f], Scene::graspRadius}, sphereHits_);
            return static_cast<long>(sphereHits_.size());
        case Pierce:
            segmentHits_.clear();
            for (std::size_t i = 0; i + 1 < s.needle.size(); ++i)
                for (int v = 0; v < 2; ++v) brute::querySegment(vessel_, vpos[v], s.needle[i + 1], s.needle[i], segmentHits_);
            return static_cast<long>(segmentHits_.size());
        case Swept:
            sweptHits_.clear();
            for (std::size_t i = 0; i + 1 < s.needle.size(); ++i)
                for (int v = 0; v < 2; ++v)
                    brute::querySweptSegment(vessel_, vprev[v], vpos[v], s.prevNeedle[i + 1], s.prevNeedle[i],
                                             s.needle[i + 1], s.needle[i], sweptHits_);
            return static_cast<long>(sweptHits_.size());
        case ThreadSelf:
            pairHits_.clear();
            brute::querySelf(thread_, s.thread, pairHits_);
            return static_cast<long>(pairHits_.size());
        case ThreadVessel:
            pairHits_.clear();
            for (int v = 0; v < 2; ++v) brute::queryPairs(thread_, s.thread, vessel_, vpos[v], pairHits_);
            return static_cast<long>(pairHits_.size());
        case ThreadJaw:
            pairHits_.clear();
            for (int f = 0; f < 2; ++f) brute::queryPairs(thread_, s.thread, forceps_, s.forceps[f], pairHits_);
            return static_cast<long>(pairHits_.size());
        case Prodding:
            pairHits_.clear();
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) brute::queryPairs(forceps_, s.forceps[f], vessel_, vpos[v], pairHits_);
            return static_cast<long>(pairHits_.size());
        case Closest:
            closest = 0;
            for (int v = 0; v < 2; ++v) {
                const ClosestHit h = brute::closestPrimitive(vessel_, vpos[v], s.needle[0]);
                n += h.found;
                closest += h.distance;
            }
            return n;
        }
        return 0;
    }

private:
    PrimitiveList vessel_, thread_, forceps_;
    std::vector<PrimitiveHit> sphereHits_;
    std::vector<SegmentHit> segmentHits_;
    std::vector<SweptHit> sweptHits_;
    std::vector<PairHit> pairHits_;
};

}  // namespace

void setMicrosimVesselMargin(double mm) { vesselMargin_mm = mm; }
std::unique_ptr<Engine> makeMicrosimEngine(const Scene& scene) { return std::make_unique<MicrosimEngine>(scene); }
std::unique_ptr<Engine> makeBruteForceEngine(const Scene& scene) { return std::make_unique<BruteForceEngine>(scene); }

}  // namespace microsim::bench::collision
