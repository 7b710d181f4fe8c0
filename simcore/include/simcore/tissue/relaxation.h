#pragma once
// The paper's quasi-static relaxation, as described: every free node in
// breadth-first order from the user-displaced (held) nodes takes x <- x + alpha f,
// with alpha from a stability bound, deformation limited to a distance from the
// displaced nodes and propagation cut off where forces fall below a threshold.
// Nodes outside the region are asleep: they cost nothing. Free nodes with an external
// force (MassSpringState::externalForces) are sources like the held nodes: they are
// visited first and wake the nodes around them.
#include <simcore/tissue/node_adjacency.h>
#include <simcore/tissue/quasi_static.h>

#include <limits>

namespace simcore {

struct RelaxationDef {
    // alpha = alphaScale / max_i lambda_max(K_ii), K_ii node i's own 3x3 stiffness
    // block at the current strains: each update is stable below alphaScale = 2.
    // The paper found alpha by trial; the benchmark searches alphaScale per mesh.
    double alphaScale = 1.0;          // dimensionless
    double alpha_mm_per_uN = 0.0;     // > 0: use this alpha instead of the bound, mm/uN
    double maxDistance_mm = std::numeric_limits<double>::infinity();  // rest distance from the nearest held node
    double forceCutoff_uN = 0.0;      // a node below this force does not pass the sweep on to its children, uN
    bool breadthFirst = true;         // false: index order (for comparison)
};

class RelaxationSolver final : public QuasiStaticSolver {
public:
    RelaxationSolver(const MassSpringTemplate& mesh, const Vec3& gravity_mm_per_s2, const RelaxationDef& def = {});
    std::string name() const override { return "relaxation"; }
    void prepare(MassSpringState& state) override;
    void iterate(MassSpringState& state) override;

    RelaxationDef& def() { return def_; }
    double alpha() const { return alpha_; }
    std::size_t activeNodes() const { return order_.size(); }
    // 1 / max_i lambda_max(K_ii) at this state (alphaScale = 1), mm/uN.
    double alphaBound(const MassSpringState& state) const;

private:
    void rebuildOrder(const MassSpringState& state);

    RelaxationDef def_;
    double alpha_ = 0.0;
    NodeAdjacency adj_;
    std::vector<int> order_;                         // free nodes to visit, BFS order
    std::vector<int> level_;                         // BFS level per node (-1: not reached)
    std::vector<std::uint8_t> hot_;                  // passed the sweep on (this sweep)
    std::vector<std::uint8_t> forced_;               // free node with a non-zero external force
    std::vector<std::uint8_t> cachedHeld_, cachedBroken_;
    double cachedDistance_ = -1.0;
    bool cachedBfs_ = true;
    bool bfsActive_ = false;  // an order from held nodes exists (the cutoff needs one)
};

}  // namespace simcore
