#include <simcore/definition_error.h>
#include <simcore/tissue/grid_multigrid.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <string>

namespace simcore {

namespace {

// Linear interpolation along one grid direction: every other index is a coarse point
// (and the last one of an open line, so that both ends stay); the others take half of
// each neighbour.
struct Coarsening1d {
    int coarseCount = 0;
    std::vector<std::array<int, 2>> from;       // coarse indices per fine index (-1: none)
    std::vector<std::array<double, 2>> weight;  // their weights
};

Coarsening1d coarsen1d(int n, bool periodic, bool keep)
{
    Coarsening1d c;
    c.from.assign(n, {-1, -1});
    c.weight.assign(n, {0.0, 0.0});
    if (keep) {
        c.coarseCount = n;
        for (int i = 0; i < n; ++i) c.from[i] = {i, -1}, c.weight[i] = {1.0, 0.0};
        return c;
    }
    // Coarse points: the even indices, plus the last of an open line when it is odd.
    std::vector<int> coarseOf(n, -1);
    for (int i = 0; i < n; i += 2) coarseOf[i] = c.coarseCount++;
    if (!periodic && (n - 1) % 2 == 1) coarseOf[n - 1] = c.coarseCount++;
    for (int i = 0; i < n; ++i) {
        if (coarseOf[i] >= 0) {
            c.from[i] = {coarseOf[i], -1};
            c.weight[i] = {1.0, 0.0};
            continue;
        }
        // Odd i: both neighbours are coarse (n - 1 is coarse on an open line; on a ring
        // of odd n, n - 1 is even and 0 follows it).
        const int lo = i - 1, hi = periodic ? (i + 1) % n : i + 1;
        c.from[i] = {coarseOf[lo], coarseOf[hi]};
        c.weight[i] = {0.5, 0.5};
    }
    return c;
}

// 3x3 diagonal blocks of a (block size 3), inverted; an empty block becomes the identity.
std::vector<Eigen::Matrix3d> inverseDiagonalBlocks(const Eigen::SparseMatrix<double>& a)
{
    const int blocks = static_cast<int>(a.rows() / 3);
    std::vector<Eigen::Matrix3d> d(blocks, Eigen::Matrix3d::Zero());
    for (int col = 0; col < a.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it)
            if (it.row() / 3 == col / 3) d[col / 3](it.row() % 3, col % 3) = it.value();
    for (auto& m : d) {
        if (m.diagonal().maxCoeff() <= 0.0) m.setIdentity();
        else m = m.inverse().eval();
    }
    return d;
}

// y = scale * blockdiag(d) x. Raw loops: the ci build keeps Eigen's range checks, which
// made segment<3>() access cost more than the arithmetic.
void applyBlocks(const std::vector<Eigen::Matrix3d>& d, const Eigen::VectorXd& x, Eigen::VectorXd& y, double scale)
{
    y.resize(x.size());  // no-op when already sized
    const double* xp = x.data();
    double* yp = y.data();
    for (std::size_t b = 0; b < d.size(); ++b) {
        const double* m = d[b].data();  // column-major
        const double x0 = xp[3 * b], x1 = xp[3 * b + 1], x2 = xp[3 * b + 2];
        for (int i = 0; i < 3; ++i) yp[3 * b + i] = scale * (m[i] * x0 + m[3 + i] * x1 + m[6 + i] * x2);
    }
}

}  // namespace

void linkProduct(const std::vector<std::array<int, 2>>& linkDofs, const std::vector<Eigen::Matrix3d>& blocks,
                 const Eigen::VectorXd& x, Eigen::VectorXd& y)
{
    y.setZero(x.size());
    const double* xp = x.data();
    double* yp = y.data();
    for (std::size_t l = 0; l < linkDofs.size(); ++l) {
        const int a = linkDofs[l][0], b = linkDofs[l][1];
        if (a < 0 && b < 0) continue;
        double d[3] = {0.0, 0.0, 0.0};
        if (a >= 0) d[0] = xp[3 * a], d[1] = xp[3 * a + 1], d[2] = xp[3 * a + 2];
        if (b >= 0) d[0] -= xp[3 * b], d[1] -= xp[3 * b + 1], d[2] -= xp[3 * b + 2];
        const double* m = blocks[l].data();
        for (int i = 0; i < 3; ++i) {
            const double h = m[i] * d[0] + m[3 + i] * d[1] + m[6 + i] * d[2];
            if (a >= 0) yp[3 * a + i] += h;
            if (b >= 0) yp[3 * b + i] -= h;
        }
    }
}

struct GridMultigrid::Level {
    int rings = 0, around = 0;   // grid of this level
    int blocks = 0;              // vector length / 3 (level 0: dofs; coarser: grid nodes)
    Eigen::SparseMatrix<double> a;    // operator (level 0: unless matrix-free links are set)
    Eigen::SparseMatrix<double> p;    // prolongation from the next coarser level
    Eigen::SparseMatrix<double> pt;   // restriction, its transpose
    std::vector<Eigen::Matrix3d> dinv;  // inverse 3x3 diagonal blocks
    double lambdaMax = 2.0;           // of D^-1 A
    // Workspace of apply(), sized once (large temporaries each cost page faults).
    mutable Eigen::VectorXd b, x, r, d, ad, z;
};

struct GridMultigrid::Coarsest {
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt;
    // Pattern of the matrix the symbolic analysis was made for (compressed columns).
    std::vector<int> outer, inner;
    bool analysed = false;
};

GridMultigrid::GridMultigrid(const NodeGrid& grid, std::vector<int> dof, int dofCount, const GridMultigridDef& def)
    : def_(def), grid_(grid), dof_(std::move(dof)), dofCount_(dofCount), coarsest_(std::make_unique<Coarsest>())
{
    if (grid_.empty() || grid_.nodeCount() != dof_.size())
        throw DefinitionError("GridMultigrid.grid", "must cover the " + std::to_string(dof_.size()) + " nodes of the dof map");
    checkDef();
    active_.assign(dofCount_, 1);
}

GridMultigrid::~GridMultigrid() = default;

void GridMultigrid::checkDef() const
{
    if (def_.smootherDegree < 1) throw DefinitionError("GridMultigridDef.smootherDegree", "must be at least 1");
    if (def_.coarseSmootherDegree < 1)
        throw DefinitionError("GridMultigridDef.coarseSmootherDegree", "must be at least 1");
    if (!(def_.smootherRange > 1.0)) throw DefinitionError("GridMultigridDef.smootherRange", "must be > 1");
}

int GridMultigrid::levelCount() const { return static_cast<int>(levels_.size()); }

std::vector<int> GridMultigrid::levelSizes() const
{
    std::vector<int> s;
    for (const auto& l : levels_) s.push_back(l.blocks);
    return s;
}

std::vector<long> GridMultigrid::levelNonZeros() const
{
    std::vector<long> s;
    for (const auto& l : levels_) s.push_back(static_cast<long>(l.a.nonZeros()));
    return s;
}

void GridMultigrid::setOperator(const Eigen::SparseMatrix<double>& a, const std::vector<std::uint8_t>& active)
{
    if (a.rows() != 3 * dofCount_ || a.cols() != 3 * dofCount_)
        throw DefinitionError("GridMultigrid.setOperator", "matrix size does not match 3 x dofCount");
    checkDef();
    active_ = active.empty() ? std::vector<std::uint8_t>(dofCount_, 1) : active;
    levels_.clear();

    // Level 0 in dof space; inactive blocks decoupled (identity rows and columns).
    Level fine;
    fine.rings = grid_.rings;
    fine.around = grid_.around;
    fine.blocks = dofCount_;
    fine.a = a;
    for (int col = 0; col < fine.a.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fine.a, col); it; ++it)
            if (!active_[it.row() / 3] || !active_[col / 3]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
    fine.a.prune(0.0);
    levels_.push_back(std::move(fine));

    // Row of each (layer, ring, k) node of a level in that level's vector (-1: none).
    auto rowOf = [&](int level, int node) -> int {
        if (level > 0) return node;
        const int d = dof_[node];
        return d >= 0 && active_[d] ? d : -1;
    };
    for (;;) {
        Level& f = levels_.back();
        const int level = static_cast<int>(levels_.size()) - 1;
        const int nodes = grid_.layers * f.rings * f.around;
        const bool keepRings = f.rings < 4, keepAround = f.around < 8;
        if (nodes <= def_.coarsestNodes || (keepRings && keepAround)) break;
        const Coarsening1d cr = coarsen1d(f.rings, false, keepRings);
        const Coarsening1d ck = coarsen1d(f.around, true, keepAround);
        Level c;
        c.rings = cr.coarseCount;
        c.around = ck.coarseCount;
        c.blocks = grid_.layers * c.rings * c.around;
        std::vector<Eigen::Triplet<double>> t;
        for (int layer = 0; layer < grid_.layers; ++layer)
            for (int r = 0; r < f.rings; ++r)
                for (int k = 0; k < f.around; ++k) {
                    const int row = rowOf(level, (layer * f.rings + r) * f.around + k);
                    if (row < 0) continue;
                    for (int i = 0; i < 2; ++i)
                        for (int j = 0; j < 2; ++j) {
                            if (cr.from[r][i] < 0 || ck.from[k][j] < 0) continue;
                            const int col = (layer * c.rings + cr.from[r][i]) * c.around + ck.from[k][j];
                            const double w = cr.weight[r][i] * ck.weight[k][j];
                            for (int e = 0; e < 3; ++e) t.emplace_back(3 * row + e, 3 * col + e, w);
                        }
                }
        f.p.resize(3 * f.blocks, 3 * c.blocks);
        f.p.setFromTriplets(t.begin(), t.end());
        f.pt = f.p.transpose();
        // The conservative product, then exact zeros dropped: the same sums in the same
        // order as Eigen's pruning product (.pruned()), whose per-column linked-list
        // accumulator made this product most of a rebuild's cost.
        c.a = f.pt * (f.a * f.p);
        c.a.prune(0.0);
        // Coarse nodes without support (every fine node around them fixed or held):
        // identity rows so the level stays positive definite.
        std::vector<std::uint8_t> has(c.blocks, 0);
        for (int col = 0; col < c.a.outerSize(); ++col)
            for (Eigen::SparseMatrix<double>::InnerIterator it(c.a, col); it; ++it)
                if (it.row() == col && it.value() > 0.0) has[col / 3] = 1;
        std::vector<Eigen::Triplet<double>> id;
        for (int b = 0; b < c.blocks; ++b)
            if (!has[b])
                for (int e = 0; e < 3; ++e) id.emplace_back(3 * b + e, 3 * b + e, 1.0);
        if (!id.empty()) {
            Eigen::SparseMatrix<double> eye(c.a.rows(), c.a.cols());
            eye.setFromTriplets(id.begin(), id.end());
            c.a += eye;
        }
        levels_.push_back(std::move(c));
    }

    // Smoother bounds: lambda_max of D^-1 A by power iteration (deterministic start),
    // with a margin; the coarsest level is factored instead.
    // The finest level's bounds come from the link blocks when they are set (the
    // setFineBlocks() call below replaces them), so they are not estimated then.
    const bool fineFromBlocks = fineBlocks_ && fineBlocks_->size() == linkDofs_.size() && levels_.size() > 1;
    for (std::size_t l = fineFromBlocks ? 1 : 0; l + 1 < levels_.size(); ++l) {
        Level& lv = levels_[l];
        lv.dinv = inverseDiagonalBlocks(lv.a);
        Eigen::VectorXd x(3 * lv.blocks), y, z;
        for (int i = 0; i < x.size(); ++i) x[i] = 1.0 + 0.5 * std::sin(0.7 * i + 0.3 * (i % 7));
        double lambda = 1.0;
        for (int it = 0; it < 15; ++it) {
            y = lv.a * x;
            applyBlocks(lv.dinv, y, z, 1.0);
            lambda = z.norm() / std::max(x.norm(), 1e-300);
            x = z / std::max(z.norm(), 1e-300);
        }
        lv.lambdaMax = 1.1 * lambda;
    }
    factorCoarsest();
    if (coarsest_->llt.info() != Eigen::Success) {
        // A floating mesh (no clamp, nothing held): rigid motions make the stiffness
        // singular. Shift the coarsest level like the Cholesky preconditioner does; the
        // V-cycle stays a symmetric positive definite preconditioner.
        Eigen::SparseMatrix<double> shifted = levels_.back().a;
        double diag = 0.0;
        for (int i = 0; i < shifted.rows(); ++i) diag = std::max(diag, shifted.coeff(i, i));
        for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) += 1e-2 * diag;
        coarsest_->llt.compute(shifted);
        coarsest_->analysed = false;  // the analysis is now the shifted matrix's
        if (coarsest_->llt.info() != Eigen::Success)
            throw DefinitionError("GridMultigrid.setOperator", "coarsest operator is not positive semi-definite");
    }
    updateFineDofs();
    if (fineBlocks_ && fineBlocks_->size() == linkDofs_.size()) setFineBlocks(*fineBlocks_);
}

void GridMultigrid::factorCoarsest()
{
    // The fill-reducing ordering and the factor's structure depend on the pattern
    // alone: a held set that changes the coarsest level's values but not its pattern
    // (most changes do) reuses them, and the factor is the one compute() would give.
    const Eigen::SparseMatrix<double>& a = levels_.back().a;
    Coarsest& c = *coarsest_;
    const bool samePattern = c.analysed && c.outer.size() == static_cast<std::size_t>(a.outerSize() + 1) &&
                             c.inner.size() == static_cast<std::size_t>(a.nonZeros()) &&
                             std::equal(c.outer.begin(), c.outer.end(), a.outerIndexPtr()) &&
                             std::equal(c.inner.begin(), c.inner.end(), a.innerIndexPtr());
    if (!samePattern) {
        c.llt.analyzePattern(a);
        c.outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
        c.inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
        c.analysed = true;
    }
    c.llt.factorize(a);
}

void GridMultigrid::setFineLinks(const std::vector<std::array<int, 2>>& linkDofs)
{
    linkDofs_ = linkDofs;
    updateFineDofs();
}

void GridMultigrid::setFineActive(const std::vector<std::uint8_t>& active)
{
    if (active.size() != active_.size())
        throw DefinitionError("GridMultigrid.setFineActive", "one flag per dof block expected");
    if (linkDofs_.empty()) throw DefinitionError("GridMultigrid.setFineActive", "needs setFineLinks()");
    active_ = active;
    updateFineDofs();
}

void GridMultigrid::updateFineDofs()
{
    fineDofs_.resize(linkDofs_.size());
    for (std::size_t l = 0; l < linkDofs_.size(); ++l)
        for (int e = 0; e < 2; ++e) {
            const int d = linkDofs_[l][e];
            fineDofs_[l][e] = d >= 0 && active_[d] ? d : -1;
        }
}

void GridMultigrid::setFineBlocks(const std::vector<Eigen::Matrix3d>& blocks)
{
    if (blocks.size() != linkDofs_.size())
        throw DefinitionError("GridMultigrid.setFineBlocks", "one block per link of setFineLinks() expected");
    fineBlocks_ = &blocks;
    if (levels_.size() < 2) return;
    // Block Jacobi of the link operator. For a sum of positive semi-definite link terms
    // x^T A x <= 2 x^T D x, so lambda_max(D^-1 A) <= 2 without estimating it.
    Level& f = levels_.front();
    f.dinv.assign(dofCount_, Eigen::Matrix3d::Zero());
    for (std::size_t l = 0; l < fineDofs_.size(); ++l)
        for (int e = 0; e < 2; ++e)
            if (fineDofs_[l][e] >= 0) f.dinv[fineDofs_[l][e]] += blocks[l];
    for (auto& m : f.dinv) {
        if (m.diagonal().maxCoeff() <= 0.0) m.setIdentity();
        else m = m.inverse().eval();
    }
    f.lambdaMax = 2.0;
}

void GridMultigrid::multiply(int level, const Eigen::VectorXd& x, Eigen::VectorXd& y) const
{
    if (level > 0 || !fineBlocks_) {
        y.noalias() = levels_[level].a * x;
        return;
    }
    linkProduct(fineDofs_, *fineBlocks_, x, y);
}

// Chebyshev iteration on A x = b with the block-Jacobi preconditioner, eigenvalues of
// D^-1 A assumed in [lambda_max / range, lambda_max], on the level's workspace (b, x,
// r). r enters as b - A x when zeroGuess (x = 0, r = b) and leaves updated then; a
// post-smoothing computes it and leaves it stale.
void GridMultigrid::smooth(int level, bool zeroGuess, int degree) const
{
    const Level& lv = levels_[level];
    const double hi = lv.lambdaMax, lo = hi / def_.smootherRange;
    const double theta = 0.5 * (hi + lo), delta = 0.5 * (hi - lo), sigma = theta / delta;
    double rho = 1.0 / sigma;
    if (!zeroGuess) {
        multiply(level, lv.x, lv.ad);
        lv.r = lv.b - lv.ad;
    }
    applyBlocks(lv.dinv, lv.r, lv.d, 1.0 / theta);
    for (int k = 0; k < degree; ++k) {
        lv.x += lv.d;
        if (k + 1 == degree && !zeroGuess) break;
        multiply(level, lv.d, lv.ad);
        lv.r -= lv.ad;
        if (k + 1 == degree) break;
        const double rhoNew = 1.0 / (2.0 * sigma - rho);
        applyBlocks(lv.dinv, lv.r, lv.z, 2.0 * rhoNew / delta);
        lv.d = rhoNew * rho * lv.d + lv.z;
        rho = rhoNew;
    }
}

// Solves (approximately) on the level's workspace: b in, x out.
void GridMultigrid::vcycle(int level, int degree) const
{
    const Level& lv = levels_[level];
    if (level + 1 == static_cast<int>(levels_.size())) {
        lv.x = coarsest_->llt.solve(lv.b);
        return;
    }
    const Level& next = levels_[level + 1];
    lv.x.setZero(lv.b.size());
    lv.r = lv.b;
    smooth(level, true, degree);
    next.b.noalias() = lv.pt * lv.r;
    vcycle(level + 1, degree);
    lv.x.noalias() += lv.p * next.x;
    smooth(level, false, degree);
}

void GridMultigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    if (levels_.empty()) throw DefinitionError("GridMultigrid.apply", "setOperator() was not called");
    const Level& fine = levels_.front();
    fine.b = r;
    maskInactive(fine.b);
    vcycle(0, def_.smootherDegree);
    z = fine.x;
    maskInactive(z);
}

void GridMultigrid::applyCoarse(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    if (levels_.size() < 2) {
        apply(r, z);
        return;
    }
    const Level& fine = levels_.front();
    fine.b = r;
    maskInactive(fine.b);
    levels_[1].b.noalias() = fine.pt * fine.b;
    vcycle(1, def_.coarseSmootherDegree);
    z.noalias() = fine.p * levels_[1].x;
    maskInactive(z);
}

void GridMultigrid::maskInactive(Eigen::VectorXd& v) const
{
    for (int d = 0; d < dofCount_; ++d)
        if (!active_[d]) v.segment<3>(3 * d).setZero();
}

}  // namespace simcore
