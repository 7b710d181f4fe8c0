#include <simcore/tissue/relaxation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>

namespace simcore {

RelaxationSolver::RelaxationSolver(const MassSpringTemplate& mesh, const Vec3& gravity, const RelaxationDef& def)
    : QuasiStaticSolver(mesh, gravity), def_(def), adj_(buildNodeAdjacency(mesh))
{
    const std::size_t n = mesh.nodeCount();
    hot_.assign(n, 0);
    forced_.assign(n, 0);
}

double RelaxationSolver::alphaBound(const MassSpringState& s) const
{
    // x_i <- x_i + alpha f_i changes node i's error by (I - alpha K_ii), K_ii its own
    // 3x3 stiffness block: stable while alpha lambda_max(K_ii) < 2 for every node.
    // The bound alpha = 1 / max_i lambda_max(K_ii) sits at half that limit.
    const std::size_t n = model_.nodeCount();
    std::vector<Eigen::Matrix3d> block(n, Eigen::Matrix3d::Zero());
    for (std::size_t l = 0; l < model_.linkCount(); ++l) {
        if (s.broken[l]) continue;
        const int a = model_.linkNode(l, 0), b = model_.linkNode(l, 1);
        const Vec3 d = s.positions[b] - s.positions[a];
        const double len = d.norm();
        const LinkTension t = model_.tension(l, len);
        const Vec3 u = d / len;
        const double g = std::max(t.tension / len, 0.0);
        const Eigen::Matrix3d h = (t.slope - g) * u * u.transpose() + g * Eigen::Matrix3d::Identity();
        block[a] += h;
        block[b] += h;
    }
    double lmax = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
        if (s.constrained(model_.mesh(), a)) continue;
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
        es.computeDirect(block[a], Eigen::EigenvaluesOnly);
        lmax = std::max(lmax, es.eigenvalues().maxCoeff());
    }
    return lmax > 0.0 ? 1.0 / lmax : 0.0;
}

void RelaxationSolver::rebuildOrder(const MassSpringState& s)
{
    const auto& m = model_.mesh();
    const std::size_t n = m.nodeCount();
    order_.clear();
    level_.assign(n, -1);
    // Sources of deformation: the held (user-displaced) nodes, and the free nodes an
    // external force acts on (suture, contact): they wake their neighbourhood too.
    std::vector<int> held, seeds;
    for (std::size_t a = 0; a < n; ++a)
        if (s.held[a]) held.push_back(static_cast<int>(a));
    seeds = held;
    for (std::size_t a = 0; a < n; ++a)
        if (forced_[a]) seeds.push_back(static_cast<int>(a));
    // Rest distance to the nearest source (few sources: direct).
    auto withinReach = [&](int a) {
        if (!std::isfinite(def_.maxDistance_mm) || seeds.empty()) return true;
        for (int h : seeds)
            if ((m.restPositions[a] - m.restPositions[h]).norm() <= def_.maxDistance_mm) return true;
        return false;
    };
    bfsActive_ = !seeds.empty() && def_.breadthFirst;
    if (!bfsActive_) {
        // Nothing displaced (e.g. sag under gravity) or index order requested.
        for (std::size_t a = 0; a < n; ++a)
            if (!s.constrained(m, a) && withinReach(static_cast<int>(a))) {
                order_.push_back(static_cast<int>(a));
                level_[a] = 1;
            }
        for (int h : held) level_[h] = 0;
        return;
    }
    // Held nodes are level 0; forced free nodes are visited first, at level 1.
    std::deque<int> queue;
    for (int h : held) {
        level_[h] = 0;
        queue.push_back(h);
    }
    for (std::size_t a = 0; a < n; ++a)
        if (forced_[a]) {
            level_[a] = 1;
            order_.push_back(static_cast<int>(a));
            queue.push_back(static_cast<int>(a));
        }
    while (!queue.empty()) {
        const int a = queue.front();
        queue.pop_front();
        for (int e = adj_.begin(a); e < adj_.end(a); ++e) {
            const int b = adj_.node[e];
            if (s.broken[adj_.link[e]] || level_[b] >= 0) continue;
            if (m.fixed[b] || s.held[b] || !withinReach(b)) continue;
            level_[b] = level_[a] + 1;
            order_.push_back(b);
            queue.push_back(b);
        }
    }
}

void RelaxationSolver::prepare(MassSpringState& s)
{
    model_.checkExternal(s.externalForces);
    const auto& m = model_.mesh();
    bool forcedChanged = false;
    for (std::size_t a = 0; a < m.nodeCount(); ++a) {
        const auto f = static_cast<std::uint8_t>(!s.externalForces.empty() && !s.constrained(m, a)
                                                 && s.externalForces[a] != Vec3::Zero());
        forcedChanged = forcedChanged || f != forced_[a];
        forced_[a] = f;
    }
    if (forcedChanged || s.held != cachedHeld_ || s.broken != cachedBroken_ || def_.maxDistance_mm != cachedDistance_
        || def_.breadthFirst != cachedBfs_) {
        rebuildOrder(s);
        cachedHeld_ = s.held;
        cachedBroken_ = s.broken;
        cachedDistance_ = def_.maxDistance_mm;
        cachedBfs_ = def_.breadthFirst;
    }
    alpha_ = def_.alpha_mm_per_uN > 0.0 ? def_.alpha_mm_per_uN : def_.alphaScale * alphaBound(s);
}

void RelaxationSolver::iterate(MassSpringState& s)
{
    const auto& m = model_.mesh();
    const Vec3 g = model_.gravity();
    const bool cut = def_.forceCutoff_uN > 0.0 && bfsActive_;
    for (std::size_t a = 0; a < m.nodeCount(); ++a) hot_[a] = level_[a] == 0 ? 1 : 0;
    auto& x = s.positions;
    for (int a : order_) {
        if (cut) {
            // Propagation: a node moves only when a node one level closer to the
            // displaced nodes carried a force above the cutoff in this sweep.
            bool fed = forced_[a] != 0;
            for (int e = adj_.begin(a); e < adj_.end(a) && !fed; ++e) {
                const int b = adj_.node[e];
                fed = level_[b] == level_[a] - 1 && hot_[b];
            }
            if (!fed) continue;
        }
        Vec3 f = m.masses[a] * g;
        if (!s.externalForces.empty()) f += s.externalForces[a];
        for (int e = adj_.begin(a); e < adj_.end(a); ++e) {
            const int l = adj_.link[e];
            if (s.broken[l]) continue;
            const Vec3 d = x[adj_.node[e]] - x[a];
            const double len = d.norm();
            f += (model_.tension(l, len).tension / len) * d;
        }
        x[a] += alpha_ * f;
        if (!cut || f.norm() >= def_.forceCutoff_uN) hot_[a] = 1;
    }
}

}  // namespace simcore
