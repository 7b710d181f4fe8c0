#pragma once
// Geometric multigrid V-cycle for the stiffness of a mesh laid out on a structured
// node grid (NodeGrid: layers x rings x around, around periodic), used as the
// preconditioner of the Newton-PCG solver. Each level halves the rings and the nodes
// around (linear interpolation in grid index, layers kept: the wall's bending lives in
// the difference between the hulls), coarse operators are Galerkin products P^T A P,
// the smoother is Chebyshev-accelerated 3x3 block Jacobi, and the coarsest level is a
// sparse Cholesky factor. One application costs a few sweeps over the links, O(nodes),
// where a triangular solve pair over a Cholesky factor of the whole vessel grows with
// its fill (a long tube's ring separators).
#include <simcore/tissue/mass_spring.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <array>
#include <memory>
#include <vector>

namespace simcore {

struct GridMultigridDef {
    int smootherDegree = 2;       // Chebyshev degree of each pre- and post-smoothing (1: damped block Jacobi)
    double smootherRange = 8.0;   // the smoother targets [lambda_max / range, lambda_max] of D^-1 A (dimensionless)
    int coarsestNodes = 400;      // grid nodes at which coarsening stops and a sparse Cholesky takes over
    // Chebyshev degree of applyCoarse()'s smoothing. 1 halves its cost at 10k nodes
    // (0.58 against 1.06 ms) for a little less of the predictor's error removed (tracking
    // benchmark at 2 ms: 3.2 % of delta against 2.7 %; docs/tissue.md, session 9).
    int coarseSmootherDegree = 1;
};

// y = sum over links of H_l (x_i - x_j) added at i, subtracted at j (ends: dof blocks,
// -1 for none): the stiffness product from per-link 3x3 blocks, matrix-free.
void linkProduct(const std::vector<std::array<int, 2>>& linkDofs, const std::vector<Eigen::Matrix3d>& blocks,
                 const Eigen::VectorXd& x, Eigen::VectorXd& y);

class GridMultigrid {
public:
    // dof[node]: block (three consecutive scalar dofs) of each grid node, -1 when the
    // node is not a dof (fixed); dofCount blocks in all.
    GridMultigrid(const NodeGrid& grid, std::vector<int> dof, int dofCount, const GridMultigridDef& def = {});
    ~GridMultigrid();
    GridMultigrid(const GridMultigrid&) = delete;
    GridMultigrid& operator=(const GridMultigrid&) = delete;

    // Builds the hierarchy from a (3 dofCount square, SPD on the active blocks, both
    // triangles stored). active[block] == 0 (a held node) removes the block: zero in
    // every correction, as if it were fixed. Call again when the active set changes.
    void setOperator(const Eigen::SparseMatrix<double>& a, const std::vector<std::uint8_t>& active);
    // Optional matrix-free finest level: A x = sum over links of H_l (x_i - x_j) at i and
    // its negative at j (linkDofs: blocks of the ends, -1 for a fixed end; H_l positive
    // semi-definite). The coarse levels keep the Galerkin products of setOperator(), so
    // the finest smoother can follow the current tangent while the hierarchy is built
    // once per active set. setFineLinks() once, then setFineBlocks() whenever the blocks
    // change; the blocks are read by reference (they must outlive the next apply()).
    // Without them the finest level uses setOperator()'s matrix.
    void setFineLinks(const std::vector<std::array<int, 2>>& linkDofs);
    // Changes the active blocks of the finest level only (its smoother, the masks of
    // apply()); the coarse levels keep setOperator()'s operators and prolongation, so a
    // held set that changes every step costs no rebuild. Still a symmetric positive
    // definite V-cycle (the coarse correction is masked on both sides); call
    // setFineBlocks() afterwards. Needs setFineLinks().
    void setFineActive(const std::vector<std::uint8_t>& active);
    void setFineBlocks(const std::vector<Eigen::Matrix3d>& blocks);

    // z = one V-cycle applied to r (3 dofCount), from a zero guess; a fixed linear,
    // symmetric positive definite map. z is zero on inactive blocks.
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
    // z = the coarse-grid correction alone, P V(P^T r) with the V-cycle starting at the
    // second level (smoothing of degree coarseSmootherDegree): the smooth part of A^-1 r,
    // which the finest smoothing (most of apply()'s cost) would only refine. Also a
    // fixed linear, symmetric positive semi-definite map. With a single level, apply().
    void applyCoarse(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

    // Settings; changes take effect at the next setOperator().
    GridMultigridDef& def() { return def_; }
    int levelCount() const;
    // Grid nodes per level, finest first (the finest counts dofs blocks).
    std::vector<int> levelSizes() const;
    // Nonzeros of each level's assembled operator, finest first.
    std::vector<long> levelNonZeros() const;

private:
    struct Level;
    struct Coarsest;
    void multiply(int level, const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
    void smooth(int level, bool zeroGuess, int degree) const;
    void vcycle(int level, int degree) const;
    void maskInactive(Eigen::VectorXd& v) const;

    GridMultigridDef def_;
    NodeGrid grid_;
    std::vector<int> dof_;
    int dofCount_ = 0;
    std::vector<Level> levels_;
    std::unique_ptr<Coarsest> coarsest_;
    std::vector<std::uint8_t> active_;
    std::vector<std::array<int, 2>> linkDofs_;  // as given
    std::vector<std::array<int, 2>> fineDofs_;  // link ends, inactive ones as -1
    const std::vector<Eigen::Matrix3d>* fineBlocks_ = nullptr;
    void updateFineDofs();
    void factorCoarsest();
    void checkDef() const;
};

}  // namespace simcore
