#include <simcore/collision/sphere_tree.h>
#include <simcore/definition_error.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace simcore {

namespace {
// Padding that keeps "every sphere contains what it bounds" true after rounding:
// distances in millimetre scenes are exact to ~1e-15 mm, this is a thousand times that.
double pad(double r) { return r + 1e-12 * (1.0 + r); }
}  // namespace

Sphere enclosingSphere(const Sphere& a, const Sphere& b)
{
    const Vec3 d = b.center - a.center;
    const double dist = d.norm();
    if (dist + b.radius <= a.radius) return a;
    if (dist + a.radius <= b.radius) return b;
    const double R = 0.5 * (dist + a.radius + b.radius);
    // dist > 0 here: with dist == 0 one of the two tests above holds.
    return {a.center + ((R - a.radius) / dist) * d, pad(R)};
}

SphereTree::SphereTree(PrimitiveList primitives, std::span<const Vec3> positions, const SphereTreeDef& def)
    : prims_(std::move(primitives)), def_(def)
{
    if (def_.leafSize < 1 || def_.leafSize > 8)
        throw DefinitionError("SphereTreeDef.leafSize", "must be in 1..8, got " + std::to_string(def_.leafSize));
    if (def_.degradationCheckInterval < 1)
        throw DefinitionError("SphereTreeDef.degradationCheckInterval",
                              "must be >= 1, got " + std::to_string(def_.degradationCheckInterval));
    if (!(def_.refitMargin_mm >= 0.0) || !std::isfinite(def_.refitMargin_mm))
        throw DefinitionError("SphereTreeDef.refitMargin_mm", "must be finite and >= 0, got " + std::to_string(def_.refitMargin_mm));
    if (!(def_.rebuildDegradation >= 1.0))
        throw DefinitionError("SphereTreeDef.rebuildDegradation",
                              "must be >= 1 (1 = as built), got " + std::to_string(def_.rebuildDegradation));
    validate(prims_, positions.size());
    rebuild(positions);
}

void SphereTree::rebuild(std::span<const Vec3> positions)
{
    const int n = static_cast<int>(prims_.size());
    spheres_.clear();
    first_.clear();
    count_.clear();
    order_.resize(n);
    for (int i = 0; i < n; ++i) order_[i] = i;
    if (n == 0) return;

    const int used = prims_.nodesPerPrimitive();
    std::vector<Vec3> centroid(n);
    for (int i = 0; i < n; ++i) {
        Vec3 c = Vec3::Zero();
        for (int k = 0; k < used; ++k) c += positions[prims_.nodes[i][k]];
        centroid[i] = c / used;
    }

    struct Task {
        int node, begin, end;
    };
    std::vector<Task> stack;
    auto newNode = [&] {
        spheres_.emplace_back();
        first_.push_back(0);
        count_.push_back(0);
        return static_cast<int>(spheres_.size()) - 1;
    };
    stack.push_back({newNode(), 0, n});
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        if (t.end - t.begin <= def_.leafSize) {
            first_[t.node] = t.begin;
            count_[t.node] = t.end - t.begin;
            continue;
        }
        Eigen::AlignedBox3d box;
        for (int i = t.begin; i < t.end; ++i) box.extend(centroid[order_[i]]);
        int axis = 0;
        box.sizes().maxCoeff(&axis);
        const int mid = (t.begin + t.end) / 2;
        std::nth_element(order_.begin() + t.begin, order_.begin() + mid, order_.begin() + t.end,
                         [&](int a, int b) { return centroid[a][axis] < centroid[b][axis]; });
        const int left = newNode();
        newNode();
        first_[t.node] = left;
        stack.push_back({left + 1, mid, t.end});
        stack.push_back({left, t.begin, mid});
    }
    leafNodeFirst_.assign(spheres_.size() + 1, 0);
    leafNodes_.clear();
    std::vector<std::int32_t> scratch;
    for (int node = 0; node < nodeCount(); ++node) {
        leafNodeFirst_[node] = static_cast<std::int32_t>(leafNodes_.size());
        if (count_[node] == 0) continue;
        scratch.clear();
        for (int j = 0; j < count_[node]; ++j)
            for (int k = 0; k < used; ++k) scratch.push_back(prims_.nodes[order_[first_[node] + j]][k]);
        std::sort(scratch.begin(), scratch.end());
        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
        leafNodes_.insert(leafNodes_.end(), scratch.begin(), scratch.end());
    }
    leafNodeFirst_[nodeCount()] = static_cast<std::int32_t>(leafNodes_.size());

    parent_.assign(spheres_.size(), -1);
    for (int node = 0; node < nodeCount(); ++node)
        if (count_[node] == 0) parent_[first_[node]] = parent_[first_[node] + 1] = node;
    // Node -> leaves (counting sort of the leaves' node lists).
    vertexLeafFirst_.assign(positions.size() + 1, 0);
    for (const auto v : leafNodes_) ++vertexLeafFirst_[v + 1];
    for (std::size_t v = 0; v < positions.size(); ++v) vertexLeafFirst_[v + 1] += vertexLeafFirst_[v];
    vertexLeaves_.resize(leafNodes_.size());
    {
        std::vector<std::int32_t> fill(vertexLeafFirst_.begin(), vertexLeafFirst_.end() - 1);
        for (int node = 0; node < nodeCount(); ++node)
            for (int j = leafNodeFirst_[node]; j < leafNodeFirst_[node + 1]; ++j) vertexLeaves_[fill[leafNodes_[j]]++] = node;
    }
    dirty_.assign(spheres_.size(), 0);
    sizeStale_.assign(spheres_.size(), 0);
    leafSize_.assign(spheres_.size(), 0.0);

    refit(positions);
    measureDegradation(positions);
    sinceCheck_ = 0;
    treeSum0_ = treeSum_;
    primitiveSizeSum0_ = primitiveSizeSum_;
    ++rebuilds_;
}

void SphereTree::refitNode(int i, std::span<const Vec3> positions)
{
    if (count_[i] > 0) {
        const std::int32_t* nd = leafNodes_.data() + leafNodeFirst_[i];
        const int cnt = leafNodeFirst_[i + 1] - leafNodeFirst_[i];
        Vec3 lo = positions[nd[0]], hi = lo;
        for (int j = 1; j < cnt; ++j) {
            const Vec3& x = positions[nd[j]];
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        const Vec3 c = 0.5 * (lo + hi);
        double r2 = 0;
        for (int j = 0; j < cnt; ++j) r2 = std::max(r2, (positions[nd[j]] - c).squaredNorm());
        spheres_[i] = {c, pad(std::sqrt(r2) + prims_.radius_mm) + def_.refitMargin_mm};
        sizeStale_[i] = 1;
    } else {
        const int l = first_[i];
        spheres_[i] = enclosingSphere(spheres_[l], spheres_[l + 1]);
        spheres_[i].radius += def_.refitMargin_mm;
    }
}

bool SphereTree::stillBounds(int i, std::span<const Vec3> positions) const
{
    const Sphere& s = spheres_[i];
    if (count_[i] > 0) {
        // The padding of refitNode keeps the test conservative under rounding.
        const double r = s.radius - prims_.radius_mm - 1e-12 * (1.0 + s.radius);
        if (!(r >= 0)) return false;
        const double r2 = r * r;
        for (int j = leafNodeFirst_[i]; j < leafNodeFirst_[i + 1]; ++j)
            if ((positions[leafNodes_[j]] - s.center).squaredNorm() > r2) return false;
        return true;
    }
    const int l = first_[i];
    for (int c = l; c <= l + 1; ++c)
        if ((spheres_[c].center - s.center).norm() + spheres_[c].radius > s.radius - 1e-12 * (1.0 + s.radius)) return false;
    return true;
}

void SphereTree::refit(std::span<const Vec3> positions)
{
    for (int i = nodeCount() - 1; i >= 0; --i) refitNode(i, positions);
    lastRefitCount_ = nodeCount();
}

void SphereTree::refit(std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes)
{
    lastRefitCount_ = 0;
    if (nodeCount() == 0) return;
    const auto vertexCount = static_cast<std::int32_t>(vertexLeafFirst_.size()) - 1;
    // Mark the moved nodes' leaves and their ancestors; a climb stops at the first
    // node already marked (its ancestors are too).
    int hi = -1, marked = 0;
    std::uint8_t* dirty = dirty_.data();
    const bool lazy = def_.refitMargin_mm > 0;
    if (!lazy && 4 * movedNodes.size() >= 3 * std::size_t(vertexCount)) {
        // Most nodes moved (a grasped wall, a lifted vessel): marking would touch
        // nearly every sphere anyway, and the full sweep gives the same spheres.
        for (const auto v : movedNodes)
            if (v < 0 || v >= vertexCount) throw std::out_of_range("SphereTree::refit: moved node " + std::to_string(v)
                                                                  + " outside [0, " + std::to_string(vertexCount) + ")");
        refit(positions);
        return;
    }
    for (const auto v : movedNodes) {
        if (v < 0 || v >= vertexCount) throw std::out_of_range("SphereTree::refit: moved node " + std::to_string(v)
                                                              + " outside [0, " + std::to_string(vertexCount) + ")");
        for (int j = vertexLeafFirst_[v]; j < vertexLeafFirst_[v + 1]; ++j) {
            int n = vertexLeaves_[j];
            hi = std::max(hi, n);
            // Lazy: ancestors are marked only when a child's sphere really changes.
            while (n >= 0 && !dirty[n]) {
                dirty[n] = 1;
                ++marked;
                n = lazy ? -1 : parent_[n];
            }
        }
    }
    if (lazy) {
        for (int i = hi; i >= 0 && marked > 0; --i) {
            if (!dirty[i]) continue;
            dirty[i] = 0;
            --marked;
            if (count_[i] > 0) sizeStale_[i] = 1;  // its primitives changed, bound or not
            if (stillBounds(i, positions)) continue;
            refitNode(i, positions);
            ++lastRefitCount_;
            const int p = parent_[i];
            if (p >= 0 && !dirty[p]) {
                dirty[p] = 1;
                ++marked;
            }
        }
        return;
    }
    // Children are stored after their parents: a reverse sweep over the marks
    // refits every child before its parent.
    for (int i = hi; i >= 0 && marked > 0; --i) {
        if (!dirty[i]) continue;
        dirty[i] = 0;
        --marked;
        refitNode(i, positions);
        ++lastRefitCount_;
    }
}

double SphereTree::internalRadiusSum() const
{
    double sum = 0;
    for (int i = 0; i < nodeCount(); ++i)
        if (count_[i] == 0) sum += spheres_[i].radius;
    return sum;
}

double SphereTree::leafRadiusSum() const
{
    double sum = 0;
    for (int i = 0; i < nodeCount(); ++i)
        if (count_[i] > 0) sum += spheres_[i].radius;
    return sum;
}

double SphereTree::leafPrimitiveSize(int node, std::span<const Vec3> positions) const
{
    // A primitive's own size (longest edge) does not depend on the partition: the
    // reference the tree's growth is measured against.
    double sum = 0;
    for (const auto p : leafPrimitives(node)) {
        const auto& nd = prims_.nodes[p];
        const Vec3 &x0 = positions[nd[0]], &x1 = positions[nd[1]], &x2 = positions[nd[2]];
        sum += std::sqrt(std::max({(x1 - x0).squaredNorm(), (x2 - x1).squaredNorm(), (x0 - x2).squaredNorm()}));
    }
    return sum;
}

double SphereTree::measureStale(std::span<const Vec3> positions)
{
    double sum = 0;
    for (int i = 0; i < nodeCount(); ++i) {
        if (count_[i] == 0) continue;
        if (sizeStale_[i]) {
            leafSize_[i] = leafPrimitiveSize(i, positions);
            sizeStale_[i] = 0;
        }
        sum += leafSize_[i];
    }
    primitiveSizeSum_ = sum;
    treeSum_ = nodeRadiusSum();
    return degradation();
}

double SphereTree::measureDegradation(std::span<const Vec3> positions)
{
    std::fill(sizeStale_.begin(), sizeStale_.end(), std::uint8_t{1});
    return measureStale(positions);
}

double SphereTree::degradation() const
{
    if (!(treeSum0_ > 0)) return 1.0;
    const double treeGrowth = treeSum_ / treeSum0_;
    // Point clouds have no primitive size: their tree's growth alone is the measure.
    if (!(primitiveSizeSum0_ > 0) || !(primitiveSizeSum_ > 0)) return treeGrowth;
    return treeGrowth / (primitiveSizeSum_ / primitiveSizeSum0_);
}

bool SphereTree::check(std::span<const Vec3> positions, bool staleOnly)
{
    if (++sinceCheck_ < def_.degradationCheckInterval) return false;
    sinceCheck_ = 0;
    const double d = staleOnly ? measureStale(positions) : measureDegradation(positions);
    if (d <= def_.rebuildDegradation) return false;
    rebuild(positions);
    return true;
}

bool SphereTree::update(std::span<const Vec3> positions)
{
    refit(positions);
    return check(positions, false);
}

bool SphereTree::update(std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes)
{
    if (movedNodes.empty()) return false;
    refit(positions, movedNodes);
    return check(positions, true);
}

}  // namespace simcore
