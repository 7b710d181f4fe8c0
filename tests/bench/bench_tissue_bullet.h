#pragma once
// Bullet's soft body (btSoftBody: position-based links, Debian libbullet-dev) on the
// same mesh, as a peer row of the tissue benchmark.
#include "bench_tissue_scenario.h"

#include <memory>
#include <vector>

namespace microsim::bench::tissue {

class BulletPeer {
public:
    explicit BulletPeer(const Scenario& sc);
    ~BulletPeer();
    // Back to the rest shape, nothing held.
    void reset();
    // Same mesh, another scenario (another delta).
    void rebind(const Scenario& sc);
    // Places the grabs of frame f (held nodes get zero inverse mass).
    void apply(int frame);
    // One substep: predict, solve the links (piterations), integrate.
    void step();
    void positions(std::vector<simcore::Vec3>& out) const;
    int iterationsPerStep() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace microsim::bench::tissue
