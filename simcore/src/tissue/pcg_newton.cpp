#include <simcore/tissue/pcg_newton.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace simcore {

// Double precision: a float factor made the triangular solves ~1.7x faster at 1k
// nodes but the Woodbury elimination of held nodes lost its exactness (PCG then
// stalled near 1e-6 of delta).
struct PcgNewtonSolver::Factor {
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt;
    Eigen::SparseMatrix<double> k0;  // rest stiffness over the non-fixed dofs (lower and upper)
    Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic;
    std::unique_ptr<GridMultigrid> mg;  // only for a mesh with a NodeGrid
    Eigen::VectorXd solve(const Eigen::VectorXd& r) const { return llt.solve(r); }
};

PcgNewtonSolver::PcgNewtonSolver(const MassSpringTemplate& mesh, const Vec3& gravity, const PcgNewtonDef& def)
    : QuasiStaticSolver(mesh, gravity), def_(def), factor_(std::make_unique<Factor>()), adj_(buildNodeAdjacency(mesh))
{
    // Rest stiffness over every non-fixed node: the links' axial springs only
    // (no prestress at rest), positive definite once the clamps remove rigid motion.
    MassSpringState rest = restState(mesh);
    dofCount_ = freeDofMap(mesh, rest, dof_);
    const Eigen::SparseMatrix<double> k0 = model_.stiffness(rest.positions, rest.broken, dof_, dofCount_, true);
    factor_->k0 = k0;
    factor_->llt.compute(k0);
    if (factor_->llt.info() != Eigen::Success) {
        // A mesh with a floating part (no clamp): regularise with a small mass-like shift.
        Eigen::SparseMatrix<double> shifted = k0;
        double diag = 0.0;
        for (int i = 0; i < shifted.rows(); ++i) diag = std::max(diag, shifted.coeff(i, i));
        for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) += 1e-2 * diag;
        factor_->llt.compute(shifted);
    }
    heldMask_ = Eigen::VectorXd::Ones(3 * dofCount_);
    lastX_ = mesh.restPositions;
    linkDofs_.resize(model_.linkCount());
    for (std::size_t l = 0; l < linkDofs_.size(); ++l) linkDofs_[l] = {dof_[model_.linkNode(l, 0)], dof_[model_.linkNode(l, 1)]};
    if (!mesh.grid.empty() && dofCount_ > 0) {
        factor_->mg = std::make_unique<GridMultigrid>(mesh.grid, dof_, dofCount_, def_.multigrid);
        factor_->mg->setFineLinks(linkDofs_);
    }
}

PcgPreconditioner PcgNewtonSolver::effectivePreconditioner() const
{
    if (def_.preconditioner == PcgPreconditioner::Multigrid && !factor_->mg) return PcgPreconditioner::RestCholesky;
    return def_.preconditioner;
}

void PcgNewtonSolver::smoothNearHeld(MassSpringState& s) const
{
    const auto& m = model_.mesh();
    const Vec3 g = model_.gravity();
    for (int sweep = 0; sweep < def_.localSweeps; ++sweep)
        for (int a : nearHeld_) {
            Vec3 f = m.masses[a] * g;
            if (!s.externalForces.empty()) f += s.externalForces[a];
            Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
            for (int e = adj_.begin(a); e < adj_.end(a); ++e) {
                const int l = adj_.link[e];
                if (s.broken[l]) continue;
                const Vec3 d = s.positions[adj_.node[e]] - s.positions[a];
                const double len = d.norm();
                const LinkTension t = model_.tension(l, len);
                const Vec3 u = d / len;
                f += t.tension * u;
                const double geo = std::max(t.tension / len, 0.0);
                k += (t.slope - geo) * u * u.transpose() + geo * Eigen::Matrix3d::Identity();
            }
            s.positions[a] += k.ldlt().solve(f);
        }
}

PcgNewtonSolver::~PcgNewtonSolver() = default;

long PcgNewtonSolver::factorNonZeros() const
{
    return static_cast<long>(factor_->llt.matrixL().nestedExpression().nonZeros());
}

void PcgNewtonSolver::prepare(MassSpringState& s)
{
    if (def_.predictor) predict(s);
    else if (s.held != cachedHeld_ || def_.preconditioner != cachedPreconditioner_) updateConstraints(s);
}

void PcgNewtonSolver::predict(MassSpringState& s)
{
    if (s.held != cachedHeld_ || def_.preconditioner != cachedPreconditioner_) updateConstraints(s);
    if (heldDofs_.empty() || lastX_.size() != s.positions.size()) return;
    Eigen::VectorXd du(heldDofs_.size());
    for (std::size_t a = 0, k = 0; a < s.held.size(); ++a)
        if (s.held[a] && dof_[a] >= 0)
            for (int r = 0; r < 3; ++r) du[k++] = s.positions[a][r] - lastX_[a][r];
    if (du.lpNorm<Eigen::Infinity>() == 0.0) return;
    // K0 dx = E lambda with E^T dx = du: dx = W S^-1 du.
    const Eigen::VectorXd dx = w_ * capacitance_.solve(du);
    for (std::size_t a = 0; a < s.positions.size(); ++a)
        if (dof_[a] >= 0 && !s.held[a]) s.positions[a] += dx.segment<3>(3 * dof_[a]);
    smoothNearHeld(s);
    lastX_ = s.positions;
}

void PcgNewtonSolver::updateConstraints(const MassSpringState& s)
{
    cachedHeld_ = s.held;
    cachedPreconditioner_ = def_.preconditioner;
    ++constraintGeneration_;
    // Breadth-first from the held nodes, localDepth links deep.
    {
        const auto& m = model_.mesh();
        std::vector<int> level(m.nodeCount(), -1), frontier;
        for (std::size_t a = 0; a < m.nodeCount(); ++a)
            if (s.held[a]) {
                level[a] = 0;
                frontier.push_back(static_cast<int>(a));
            }
        nearHeld_.clear();
        for (int depth = 1; depth <= def_.localDepth && !frontier.empty(); ++depth) {
            std::vector<int> next;
            for (int a : frontier)
                for (int e = adj_.begin(a); e < adj_.end(a); ++e) {
                    const int b = adj_.node[e];
                    if (level[b] >= 0 || m.fixed[b] || s.held[b]) continue;
                    level[b] = depth;
                    next.push_back(b);
                    nearHeld_.push_back(b);
                }
            frontier = std::move(next);
        }
    }
    // Constraint change: E selects the held dofs; W = K0^-1 E and the capacitance
    // S = E^T W make the preconditioner the exact inverse of K0 restricted to the free
    // dofs (Woodbury), without refactoring.
    heldDofs_.clear();
    heldMask_.setOnes();
    for (std::size_t a = 0; a < s.held.size(); ++a)
        if (s.held[a] && dof_[a] >= 0)
            for (int r = 0; r < 3; ++r) {
                heldDofs_.push_back(3 * dof_[a] + r);
                heldMask_[3 * dof_[a] + r] = 0.0;
            }
    if (def_.preconditioner == PcgPreconditioner::IncompleteCholesky) {
        // Held dofs leave the system: their rows and columns become the identity.
        Eigen::SparseMatrix<double> k = factor_->k0;
        for (int col = 0; col < k.outerSize(); ++col)
            for (Eigen::SparseMatrix<double>::InnerIterator it(k, col); it; ++it)
                if (heldMask_[it.row()] == 0.0 || heldMask_[col] == 0.0)
                    it.valueRef() = it.row() == col ? 1.0 : 0.0;
        k.prune(0.0);
        factor_->ic.compute(k);
    }
    if (effectivePreconditioner() == PcgPreconditioner::Multigrid) {
        std::vector<std::uint8_t> active(dofCount_, 1);
        for (int d = 0; d < dofCount_; ++d) active[d] = heldMask_[3 * d] != 0.0;
        if (def_.keepHierarchy) {
            if (!hierarchyBuilt_) {
                factor_->mg->def() = def_.multigrid;
                factor_->mg->setOperator(factor_->k0, std::vector<std::uint8_t>(dofCount_, 1));
                hierarchyBuilt_ = true;
            }
            factor_->mg->setFineActive(active);
        } else {
            factor_->mg->def() = def_.multigrid;
            factor_->mg->setOperator(factor_->k0, active);
            hierarchyBuilt_ = false;
        }
    }
    const int c = static_cast<int>(heldDofs_.size());
    if (c == 0) {
        w_.resize(0, 0);
        return;
    }
    updateColumns();
    w_.resize(3 * dofCount_, c);
    for (int k = 0; k < c; ++k) w_.col(k) = columns_.at(heldDofs_[k]).x;
    Eigen::MatrixXd cap(c, c);
    for (int k = 0; k < c; ++k) cap.row(k) = w_.row(heldDofs_[k]);
    capacitance_.compute(0.5 * (cap + cap.transpose()));
}

void PcgNewtonSolver::updateColumns()
{
    ++columnClock_;
    std::vector<int> missing;
    for (int j : heldDofs_) {
        auto it = columns_.find(j);
        if (it == columns_.end()) missing.push_back(j);
        else it->second.lastUse = columnClock_;
    }
    if (!missing.empty()) {
        // Column by column, as Eigen's sparse triangular solve does for a block of
        // right-hand sides anyway: a column is then bit-identical however it was batched.
        Eigen::VectorXd e = Eigen::VectorXd::Zero(3 * dofCount_);
        for (int j : missing) {
            e[j] = 1.0;
            columns_[j] = Column{factor_->llt.solve(e), columnClock_};
            e[j] = 0.0;
        }
    }
    // Bounded memory: about 96 MB of columns, the held ones always kept.
    const std::size_t budget = std::max<std::size_t>(heldDofs_.size(), (96u << 20) / (sizeof(double) * 3 * dofCount_));
    if (columns_.size() <= budget) return;
    std::vector<std::pair<long, int>> byAge;
    byAge.reserve(columns_.size());
    for (const auto& [j, col] : columns_)
        if (col.lastUse != columnClock_) byAge.emplace_back(col.lastUse, j);
    std::sort(byAge.begin(), byAge.end());
    for (std::size_t k = 0; k < byAge.size() && columns_.size() > budget; ++k) columns_.erase(byAge[k].second);
}

void PcgNewtonSolver::applyPreconditioner(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    if (effectivePreconditioner() == PcgPreconditioner::Multigrid) {
        factor_->mg->apply(r, z);
        z.array() *= heldMask_.array();
        return;
    }
    if (def_.preconditioner == PcgPreconditioner::IncompleteCholesky) {
        z = factor_->ic.solve(r);
        z.array() *= heldMask_.array();
        return;
    }
    z = factor_->solve(r);
    if (!heldDofs_.empty()) {
        Eigen::VectorXd zh(heldDofs_.size());
        for (std::size_t k = 0; k < heldDofs_.size(); ++k) zh[k] = z[heldDofs_[k]];
        z.noalias() -= w_ * capacitance_.solve(zh);
        z.array() *= heldMask_.array();
    }
}

void PcgNewtonSolver::applyStiffness(const Eigen::VectorXd& p, Eigen::VectorXd& y) const
{
    linkProduct(linkDofs_, blocks_, p, y);
    if (productExact_)
        for (const auto& dg : dropped_) {
            const int a = linkDofs_[dg.link][0], b = linkDofs_[dg.link][1];
            Vec3 d = Vec3::Zero();
            if (a >= 0) d += p.segment<3>(3 * a);
            if (b >= 0) d -= p.segment<3>(3 * b);
            const Vec3 h = dg.g * (d - dg.u.dot(d) * dg.u);
            if (a >= 0) y.segment<3>(3 * a) += h;
            if (b >= 0) y.segment<3>(3 * b) -= h;
        }
    y.array() *= heldMask_.array();
}

void PcgNewtonSolver::residual(const MassSpringState& s, Eigen::VectorXd& r) const
{
    std::vector<Vec3>& f = forces_;
    model_.forces(s.positions, s.broken, f, s.externalForces);
    r.resize(3 * dofCount_);
    for (std::size_t a = 0; a < f.size(); ++a)
        if (dof_[a] >= 0) r.segment<3>(3 * dof_[a]) = f[a];
    r.array() *= heldMask_.array();
}

bool PcgNewtonSolver::residualCached(const MassSpringState& s) const
{
    const ResidualCache& c = rcache_;
    return c.valid && c.constraints == constraintGeneration_ && c.x.size() == s.positions.size() &&
           std::equal(c.x.begin(), c.x.end(), s.positions.begin(),
                      [](const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }) &&
           c.broken == s.broken && c.external.size() == s.externalForces.size() &&
           std::equal(c.external.begin(), c.external.end(), s.externalForces.begin(),
                      [](const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; });
}

void PcgNewtonSolver::linearise(const MassSpringState& s, Eigen::VectorXd& r)
{
    model_.forcesAndBlocks(s.positions, s.broken, forces_, blocks_, s.externalForces, def_.exactTangent ? &dropped_ : nullptr);
    r.resize(3 * dofCount_);
    for (std::size_t a = 0; a < forces_.size(); ++a)
        if (dof_[a] >= 0) r.segment<3>(3 * dof_[a]) = forces_[a];
    r.array() *= heldMask_.array();
}

void PcgNewtonSolver::applyPartialStep(MassSpringState& s)
{
    // The trust radius of a whole iteration, on the partial step.
    const Eigen::VectorXd& p = work_.p;
    double longest = 0.0;
    for (int a = 0; a < dofCount_; ++a) longest = std::max(longest, p.segment<3>(3 * a).norm());
    const double radius = 0.5 * model_.shortestRestLength();
    const double scale = longest > radius ? radius / longest : 1.0;
    for (std::size_t a = 0; a < s.positions.size(); ++a)
        if (dof_[a] >= 0 && !s.held[a]) s.positions[a] = cg_.x0[a] + scale * p.segment<3>(3 * dof_[a]);
    cg_.left = s.positions;
    lastX_ = s.positions;
}

void PcgNewtonSolver::cgUnit(MassSpringState& s)
{
    auto& w = work_;
    Eigen::VectorXd &r = w.r, &p = w.p, &res = w.res, &z = w.z, &dir = w.dir, &q = w.q;
    // Anyone else moving a node (a new frame, the predictor) or changing the constraints
    // closes the open iteration, and its step is no longer ours to backtrack.
    const bool untouched = cg_.constraints == constraintGeneration_ && cg_.left == s.positions &&
                           cg_.broken == s.broken && cg_.external == s.externalForces;
    if (!untouched) cg_.open = cg_.haveLast = false;
    if (cg_.open) {
        applyPreconditioner(res, z);
        const double rzNew = res.dot(z);
        dir = z + (rzNew / cg_.rz) * dir;
        cg_.rz = rzNew;
    } else {
        linearise(s, r);
        double r0 = r.norm();
        // The line search of the step that closed the last iteration, deferred to here
        // where its residual is computed anyway.
        for (int k = 0; cg_.haveLast && r0 >= cg_.r0 && k < def_.lineSearchSteps; ++k) {
            for (std::size_t a = 0; a < s.positions.size(); ++a)
                if (dof_[a] >= 0 && !s.held[a]) s.positions[a] = cg_.x0[a] + 0.5 * (s.positions[a] - cg_.x0[a]);
            linearise(s, r);
            r0 = r.norm();
        }
        cg_.haveLast = false;
        lastX_ = s.positions;
        cg_.left = s.positions;
        cg_.constraints = constraintGeneration_;
        cg_.broken = s.broken;
        cg_.external = s.externalForces;
        if (r0 == 0.0) return;
        if (effectivePreconditioner() == PcgPreconditioner::Multigrid) factor_->mg->setFineBlocks(blocks_);
        productExact_ = def_.exactTangent && !dropped_.empty();
        cg_.x0 = s.positions;
        cg_.r0 = r0;
        cg_.steps = 0;
        cg_.open = true;
        p.setZero(r.size());
        res = r;
        applyPreconditioner(res, z);
        dir = z;
        cg_.rz = res.dot(z);
    }
    applyStiffness(dir, q);
    double dq = dir.dot(q);
    if (!(dq > 0.0) && cg_.steps == 0 && productExact_) {
        productExact_ = false;
        applyStiffness(dir, q);
        dq = dir.dot(q);
    }
    ++cg_.steps;
    lastCg_ = cg_.steps;
    if (!(dq > 0.0)) {
        cg_.open = false;  // no descent along dir: the next unit linearises again
        return;
    }
    const double a = cg_.rz / dq;
    p.noalias() += a * dir;
    res.noalias() -= a * q;
    applyPartialStep(s);
    if (cg_.steps == def_.cgIterations || res.norm() <= def_.cgTolerance * cg_.r0) {
        cg_.open = false;
        cg_.haveLast = true;
    }
}

bool PcgNewtonSolver::coarseCorrection(MassSpringState& s)
{
    if (dofCount_ == 0 || effectivePreconditioner() != PcgPreconditioner::Multigrid) return false;
    prepare(s);
    cg_.open = cg_.haveLast = false;  // the nodes move: an open iteration is stale
    auto& c = coarse_;
    residual(s, c.r);
    factor_->mg->applyCoarse(c.r, c.z);
    c.z.array() *= heldMask_.array();
    double longest = 0.0;
    for (int d = 0; d < dofCount_; ++d) longest = std::max(longest, c.z.segment<3>(3 * d).squaredNorm());
    longest = std::sqrt(longest);
    if (longest == 0.0) return true;
    const double radius = 0.5 * model_.shortestRestLength();
    const double a = longest > radius ? radius / longest : 1.0;
    for (std::size_t i = 0; i < s.positions.size(); ++i)
        if (dof_[i] >= 0 && !s.held[i]) s.positions[i] += a * c.z.segment<3>(3 * dof_[i]);
    lastX_ = s.positions;
    return true;
}

void PcgNewtonSolver::iterate(MassSpringState& s)
{
    if (dofCount_ == 0) return;
    prepare(s);  // no-op unless held nodes moved since the last call
    if (def_.workUnit == PcgWorkUnit::CgStep) {
        cgUnit(s);
        return;
    }
    // Member workspace: at 10k nodes every temporary vector is a fresh mapping whose page
    // faults cost as much as a sweep over the links.
    auto& w = work_;
    Eigen::VectorXd& r = w.r;
    if (residualCached(s)) {
        std::swap(r, w.r1);
        ++reusedResiduals_;
        model_.linkBlocks(s.positions, s.broken, blocks_, def_.exactTangent ? &dropped_ : nullptr);
    } else {
        // One pass for the residual and the tangent blocks.
        model_.forcesAndBlocks(s.positions, s.broken, forces_, blocks_, s.externalForces,
                               def_.exactTangent ? &dropped_ : nullptr);
        r.resize(3 * dofCount_);
        for (std::size_t a = 0; a < forces_.size(); ++a)
            if (dof_[a] >= 0) r.segment<3>(3 * dof_[a]) = forces_[a];
        r.array() *= heldMask_.array();
    }
    rcache_.valid = false;
    const double r0 = r.norm();
    if (r0 == 0.0) {
        lastX_ = s.positions;
        return;
    }
    if (effectivePreconditioner() == PcgPreconditioner::Multigrid) factor_->mg->setFineBlocks(blocks_);
    productExact_ = def_.exactTangent && !dropped_.empty();

    // K p = r (K = -df/dx): preconditioned conjugate gradients from p = 0.
    Eigen::VectorXd &p = w.p, &res = w.res, &z = w.z, &dir = w.dir, &q = w.q;
    p.setZero(r.size());
    res = r;
    applyPreconditioner(res, z);
    dir = z;
    double rz = res.dot(z);
    lastCg_ = 0;
    for (int k = 0; k < def_.cgIterations; ++k) {
        ++lastCg_;
        applyStiffness(dir, q);
        double dq = dir.dot(q);
        if (!(dq > 0.0) && k == 0 && productExact_) {
            // Negative curvature along the first direction: the projected tangent.
            productExact_ = false;
            applyStiffness(dir, q);
            dq = dir.dot(q);
        }
        if (!(dq > 0.0)) break;
        const double a = rz / dq;
        p.noalias() += a * dir;
        res.noalias() -= a * q;
        if (res.norm() <= def_.cgTolerance * r0 || k + 1 == def_.cgIterations) break;
        applyPreconditioner(res, z);
        const double rzNew = res.dot(z);
        dir = z + (rzNew / rz) * dir;
        rz = rzNew;
    }

    // Trust radius: where the rest stiffness misses a direction the tangent has (an
    // untensioned link loaded sideways), the preconditioned step can be huge; no node
    // moves more than half the shortest link per iteration.
    double longest = 0.0;
    for (int a = 0; a < dofCount_; ++a) longest = std::max(longest, p.segment<3>(3 * a).norm());
    const double radius = 0.5 * model_.shortestRestLength();
    if (longest > radius) p *= radius / longest;

    std::vector<Vec3>& x0 = w.x0;
    x0 = s.positions;
    double t = 1.0;
    for (int k = 0; k <= def_.lineSearchSteps; ++k, t *= 0.5) {
        for (std::size_t a = 0; a < x0.size(); ++a)
            if (dof_[a] >= 0 && !s.held[a]) s.positions[a] = x0[a] + t * p.segment<3>(3 * dof_[a]);
        if (k == def_.lineSearchSteps) break;
        residual(s, w.r1);
        if (w.r1.norm() < r0) {
            rcache_.valid = true;
            rcache_.constraints = constraintGeneration_;
            rcache_.x = s.positions;
            rcache_.broken = s.broken;
            rcache_.external = s.externalForces;
            break;
        }
    }
    lastX_ = s.positions;
}

}  // namespace simcore
