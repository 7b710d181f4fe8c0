#pragma once
// Bounding-sphere hierarchy over a deforming object's primitives (Quinlan's sphere
// trees, with the update-instead-of-rebuild of deforming-object trees): built top
// down once, refitted bottom up every step, rebuilt only when the refitted tree
// has degraded. Nodes live in flat arrays; a node's children are stored next to
// each other at higher indices than the node, so a refit is one reverse sweep.
#include <simcore/collision/primitives.h>

namespace simcore {

struct Sphere {
    Vec3 center = Vec3::Zero();  // mm
    double radius = 0.0;         // mm
};

struct SphereTreeDef {
    int leafSize = 4;  // primitives per leaf, 1..8: fewer nodes to refit against more leaf tests
    // update() rebuilds when degradation() exceeds this (dimensionless, 1 = as built).
    // Uniform scaling keeps degradation at 1 and rigid motion near it; a tree whose
    // subtrees have been pulled apart (a collapsed vessel reopening, a thread folded
    // into a hairpin and straightened) grows above it.
    double rebuildDegradation = 1.5;
    // update() measures degradation on every this many calls (>= 1): the measure
    // changes slowly and costs a pass over the primitives.
    int degradationCheckInterval = 8;
    // > 0: lazy partial refits (mm). A refitted sphere is grown by this margin, and
    // a partial refit recomputes a sphere only when what it bounds has left it: a
    // leaf whose nodes moved but stay inside keeps its sphere, and a parent that
    // still contains its changed child is not touched, so small motions (tremor, a
    // slow pull) stop at the leaves. Spheres stay valid bounds but are looser and
    // depend on the motion's history. 0: every listed leaf and its ancestors are
    // recomputed exactly (equal to a full refit).
    double refitMargin_mm = 0.0;
};

class SphereTree {
public:
    SphereTree() = default;
    // Validates the primitives against positions.size() (DefinitionError) and builds.
    SphereTree(PrimitiveList primitives, std::span<const Vec3> positions, const SphereTreeDef& def = {});

    // Top-down build: split the primitives' centroids at the median of their widest axis.
    void rebuild(std::span<const Vec3> positions);
    // Bottom-up: each leaf's sphere from its primitives' nodes, each parent the
    // smallest sphere containing its two children's spheres.
    void refit(std::span<const Vec3> positions);
    // Partial refit: recomputes only the leaves holding a node of `movedNodes`
    // (indices into positions, repeats allowed) and their ancestors, keeping every
    // other sphere. When movedNodes lists every node whose position changed since
    // the last refit, the spheres equal refit(positions)'s bit for bit. Throws
    // std::out_of_range for an index outside the positions the tree was built on.
    void refit(std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes);
    // refit(); every def.degradationCheckInterval calls also measureDegradation() and
    // rebuild() if it exceeds def.rebuildDegradation. Returns true if it rebuilt.
    bool update(std::span<const Vec3> positions);
    // The same with a partial refit. Calls with no moved node change nothing and do
    // not count towards the check interval; the check re-measures only the
    // primitives of leaves refitted since the last one.
    bool update(std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes);
    // Spheres recomputed by the last refit (all of them for a full refit).
    int lastRefitCount() const { return lastRefitCount_; }
    // Measures the primitives' sizes at `positions` (those of the last refit) and
    // returns degradation().
    double measureDegradation(std::span<const Vec3> positions);

    // How much the refitted tree has grown beyond what the primitives themselves
    // have: (Σ node radii / Σ at the last build) / (Σ primitive sizes / Σ at the
    // last build), a primitive's size being its longest edge. Deformation that the
    // primitives share (stretch, bend, scaling) cancels; what remains is the
    // partition no longer matching the shape. As of the last measurement
    // (measureDegradation(), update()'s periodic check, rebuild()).
    double degradation() const;
    // Of the current spheres (a pass over the nodes).
    double nodeRadiusSum() const { return internalRadiusSum() + leafRadiusSum(); }  // mm
    double internalRadiusSum() const;  // mm
    double leafRadiusSum() const;      // mm
    double primitiveSizeSum() const { return primitiveSizeSum_; }  // mm, Σ longest edges, as last measured
    int rebuildCount() const { return rebuilds_; }

    const PrimitiveList& primitives() const { return prims_; }
    const SphereTreeDef& def() const { return def_; }
    int nodeCount() const { return static_cast<int>(spheres_.size()); }
    const std::vector<Sphere>& spheres() const { return spheres_; }
    const Sphere& sphere(int node) const { return spheres_[node]; }
    const Sphere& bounds() const { return spheres_.front(); }
    bool isLeaf(int node) const { return count_[node] > 0; }
    int firstChild(int node) const { return first_[node]; }  // the second child is firstChild + 1
    int parent(int node) const { return parent_[node]; }     // -1 for the root
    std::span<const std::int32_t> leafPrimitives(int node) const
    {
        return {order_.data() + first_[node], static_cast<std::size_t>(count_[node])};
    }

private:
    PrimitiveList prims_;
    SphereTreeDef def_;
    std::vector<Sphere> spheres_;
    std::vector<std::int32_t> first_;  // internal: first child; leaf: offset into order_
    std::vector<std::int32_t> count_;  // 0 for internal nodes, primitives for leaves
    std::vector<std::int32_t> order_;  // primitive indices grouped by leaf
    // Distinct nodes of each leaf's primitives (a vessel face's nodes are shared by
    // ~6 faces): leafNodes_[leafNodeFirst_[n] .. leafNodeFirst_[n + 1]) for node n.
    std::vector<std::int32_t> leafNodeFirst_, leafNodes_;
    std::vector<std::int32_t> parent_;
    // The inverse: the leaves holding node v are vertexLeaves_[vertexLeafFirst_[v] .. [v + 1]).
    std::vector<std::int32_t> vertexLeafFirst_, vertexLeaves_;
    std::vector<std::uint8_t> dirty_;      // partial refit's marks, all 0 between calls
    std::vector<std::uint8_t> sizeStale_;  // per node: leaf refitted since its sizes were measured
    std::vector<double> leafSize_;         // per node: Σ longest edges of a leaf's primitives, mm
    void refitNode(int node, std::span<const Vec3> positions);
    bool stillBounds(int node, std::span<const Vec3> positions) const;
    double leafPrimitiveSize(int node, std::span<const Vec3> positions) const;
    double measureStale(std::span<const Vec3> positions);
    bool check(std::span<const Vec3> positions, bool staleOnly);
    int sinceCheck_ = 0;
    int lastRefitCount_ = 0;
    double treeSum_ = 0, primitiveSizeSum_ = 0, treeSum0_ = 0, primitiveSizeSum0_ = 0;
    int rebuilds_ = 0;
};

// Smallest sphere containing both (exact, padded by a few ulps so that
// containment survives rounding).
Sphere enclosingSphere(const Sphere& a, const Sphere& b);

}  // namespace simcore
