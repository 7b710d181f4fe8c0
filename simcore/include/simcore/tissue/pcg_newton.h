#pragma once
// Fast global quasi-static solver (the vessels' default): warm-started inexact
// Newton whose linear systems are solved by conjugate gradients preconditioned with
// a sparse Cholesky factor of the rest stiffness, computed once per template.
// Holding or releasing nodes does not refactor: the factor covers every non-fixed
// node and the held ones are eliminated by a small capacitance (Woodbury) matrix.
// Each frame starts with a predictor: the free nodes take the rest-stiffness response
// W S^-1 du to the held nodes' motion du since the previous frame (O(nodes x held),
// no solve), then Newton corrects the nonlinearity. W's columns are solved once per
// dof ever held and kept, so held sets that change every step (pokes) stay cheap.
#include <simcore/tissue/grid_multigrid.h>
#include <simcore/tissue/node_adjacency.h>
#include <simcore/tissue/quasi_static.h>

#include <Eigen/Dense>
#include <memory>
#include <unordered_map>

namespace simcore {

// Preconditioner of the conjugate-gradient steps.
enum class PcgPreconditioner : std::uint8_t {
    // Exact inverse of the rest stiffness restricted to the free nodes (the Cholesky
    // factor plus the Woodbury elimination of held nodes): few iterations, but one
    // application costs a triangular solve pair over the whole factor.
    RestCholesky,
    // Incomplete Cholesky (Eigen's, AMD ordering) of the rest stiffness over the free
    // nodes, rebuilt when the held set changes: a fraction of the cost per
    // application; the exact predictor still takes the global rest response.
    IncompleteCholesky,
    // Geometric multigrid V-cycle on the mesh's NodeGrid (GridMultigrid): Galerkin
    // coarse levels of the rest stiffness over the free nodes, rebuilt when the held set
    // changes, and a finest-level smoother on the current tangent; O(nodes) per
    // application. Meshes without a grid use RestCholesky instead.
    Multigrid,
};

// What one iterate() (one work unit of step()) does.
enum class PcgWorkUnit : std::uint8_t {
    // A whole inexact Newton iteration: linearise, cgIterations CG steps, line search.
    NewtonIteration,
    // One conjugate-gradient step of the current Newton iteration, its partial step
    // x0 + p_k applied at once (CG's iterates lower the quadratic model monotonically), so
    // that a budget smaller than a whole iteration still moves the nodes. The iteration
    // stays open across calls while nobody else changes the state; the unit that opens
    // the next one checks the residual and backtracks the last step as the line search
    // would. Units: the first of an iteration linearises (one pass for residual and
    // tangent, the fine smoother's blocks) and takes one V-cycle and one product; each
    // further one takes one V-cycle and one product.
    CgStep,
};

struct PcgNewtonDef {
    // Multigrid measured best at 3k and 10k nodes in the tracking benchmark (one
    // iteration costs ~1/3 of a Cholesky-preconditioned one there; docs/tissue.md).
    PcgPreconditioner preconditioner = PcgPreconditioner::Multigrid;
    // 2: the tests' iteration counts assume it. 1 (one preconditioner application with
    // an exact step length) fits tight budgets more often (3k nodes, 10 ms: 0.56 % of
    // delta instead of 2.9 %) but converges linearly (docs/tissue.md).
    int cgIterations = 2;          // conjugate-gradient iterations per Newton iteration at most
    double cgTolerance = 1e-3;     // stop CG when the residual fell by this factor
    int lineSearchSteps = 3;       // halvings when a Newton step raises the residual
    bool predictor = true;         // linear response to the held nodes' motion at each prepare()
    // After the predictor, nonlinear block Gauss-Seidel sweeps (x_i += K_ii^-1 f_i) over
    // the nodes within localDepth links of a held node, where stiffening concentrates.
    int localSweeps = 0;           // sweeps per prepare()
    int localDepth = 3;            // links from the nearest held node
    GridMultigridDef multigrid;    // V-cycle settings (preconditioner Multigrid)
    // Multigrid: build the coarse levels once, with no node held, and follow held-set
    // changes at the finest level only (GridMultigrid::setFineActive). Off: every
    // change rebuilds the hierarchy with the held nodes removed (exact Galerkin levels).
    bool keepHierarchy = false;
    // Conjugate gradients on the exact tangent (compressed links keep their negative
    // geometric stiffness; the smoother stays on the projected one). Near buckling the
    // projected tangent is too stiff along the soft mode and Newton crawls along it.
    // Negative curvature in the first CG step falls back to the projected tangent.
    bool exactTangent = false;
    PcgWorkUnit workUnit = PcgWorkUnit::NewtonIteration;
};

class PcgNewtonSolver final : public QuasiStaticSolver {
public:
    PcgNewtonSolver(const MassSpringTemplate& mesh, const Vec3& gravity_mm_per_s2, const PcgNewtonDef& def = {});
    ~PcgNewtonSolver() override;
    std::string name() const override { return "newton-pcg"; }
    void prepare(MassSpringState& state) override;
    void iterate(MassSpringState& state) override;
    PcgNewtonDef& def() { return def_; }
    // Nonzeros of the Cholesky factor (cost of one preconditioner application).
    long factorNonZeros() const;
    // The preconditioner in use: Multigrid falls back to RestCholesky without a grid.
    PcgPreconditioner effectivePreconditioner() const;
    // Conjugate-gradient iterations of the last iterate() (at most cgIterations).
    int lastCgIterations() const { return lastCg_; }
    // PcgWorkUnit::CgStep: a Newton iteration is open, so the next unit continues it (one
    // V-cycle and one product) unless the state is changed first; otherwise it linearises.
    bool iterationOpen() const { return cg_.open; }
    // A unit of work cheaper than any CG unit, for a budget too small for one (Multigrid
    // only; otherwise it does nothing and returns false): the residual, the V-cycle's
    // coarse-grid correction of it without the finest smoothing, and a unit step along
    // it (the Galerkin coarse space's exact step for the rest stiffness), within the CG
    // steps' trust radius. The linear predictor's error is smooth and global (the
    // stiffened wall near a grab carries the far field further than the rest response
    // does); this removes much of it for under a third of an opening CG unit, so that a 2 ms
    // frame at 10k nodes gets a global correction (docs/tissue.md, session 9). Closes
    // an open CG iteration.
    bool coarseCorrection(MassSpringState& s);
    // The predictor measures the held nodes' motion from the positions the solver
    // last left (initially the rest shape); call this when the state was changed
    // behind the solver's back.
    void resetWarmStart(const MassSpringState& state) { lastX_ = state.positions; }
    // Forgets the predictor's cached columns, so that the next held set pays its solves
    // in full (a benchmark's warm-up must not pre-pay a timed grab).
    void dropCachedColumns() { columns_.clear(); }
    // Columns K0^-1 e_j held in the cache.
    std::size_t cachedColumns() const { return columns_.size(); }
    // Iterations that started from the previous line search's residual (no force pass).
    long reusedResiduals() const { return reusedResiduals_; }

private:
    struct Factor;
    void updateConstraints(const MassSpringState& state);
    void updateColumns();
    void predict(MassSpringState& state);
    void smoothNearHeld(MassSpringState& state) const;
    void applyPreconditioner(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
    void applyStiffness(const Eigen::VectorXd& p, Eigen::VectorXd& y) const;
    void residual(const MassSpringState& s, Eigen::VectorXd& r) const;
    void linearise(const MassSpringState& s, Eigen::VectorXd& r);
    void cgUnit(MassSpringState& s);
    void applyPartialStep(MassSpringState& s);

    PcgNewtonDef def_;
    std::unique_ptr<Factor> factor_;
    std::vector<int> dof_;                 // node -> dof block over non-fixed nodes (-1 fixed)
    int dofCount_ = 0;
    std::vector<int> heldDofs_;            // scalar dofs held in the current frame
    Eigen::MatrixXd w_;                    // K0^-1 E
    // K0^-1 e_j per scalar dof j ever held, most recently used kept: a column does not
    // depend on which other dofs are held, so a poke that changes the held set every
    // step pays a solve only for dofs it had not held before.
    struct Column {
        Eigen::VectorXd x;
        long lastUse = 0;
    };
    std::unordered_map<int, Column> columns_;
    long columnClock_ = 0;
    Eigen::LLT<Eigen::MatrixXd> capacitance_;  // E^T K0^-1 E
    std::vector<std::uint8_t> cachedHeld_;
    PcgPreconditioner cachedPreconditioner_ = PcgPreconditioner::RestCholesky;
    bool hierarchyBuilt_ = false;          // keepHierarchy: the all-free hierarchy exists
    std::vector<Eigen::Matrix3d> blocks_;
    std::vector<ForceModel::DroppedGeometry> dropped_;  // exactTangent: what blocks_ left out
    bool productExact_ = false;            // applyStiffness() adds dropped_
    Eigen::VectorXd heldMask_;             // 0 on held dofs, 1 elsewhere
    std::vector<Vec3> lastX_;              // positions when the solver last finished
    NodeAdjacency adj_;
    std::vector<int> nearHeld_;            // free nodes within localDepth links of a held node
    std::vector<std::array<int, 2>> linkDofs_;  // dof blocks of each link's ends (-1 fixed)
    int lastCg_ = 0;
    mutable std::vector<Vec3> forces_;     // residual() workspace
    // The line search's last residual, reused by the next iterate() while the state it
    // was evaluated on is unchanged (same positions, broken links, external forces and
    // constraint set), which saves one pass over the links per Newton iteration.
    struct ResidualCache {
        bool valid = false;
        long constraints = 0;              // constraintGeneration_ it was computed under
        std::vector<Vec3> x, external;
        std::vector<std::uint8_t> broken;
    } rcache_;
    long constraintGeneration_ = 0;
    long reusedResiduals_ = 0;
    bool residualCached(const MassSpringState& s) const;
    // PcgWorkUnit::CgStep: the open Newton iteration.
    struct OpenIteration {
        bool open = false;
        int steps = 0;                     // CG steps taken
        double r0 = 0.0, rz = 0.0;
        long constraints = 0;
        std::vector<Vec3> x0;              // positions it linearised at
        std::vector<Vec3> left;            // positions the last unit left
        std::vector<Vec3> external;        // external forces it linearised with
        std::vector<std::uint8_t> broken;  // broken links then
        bool haveLast = false;             // a finished step to backtrack (x0, r0 of it)
    } cg_;
    struct Work {
        Eigen::VectorXd r, r1, p, res, z, dir, q;
        std::vector<Vec3> x0;
    } work_;
    struct Coarse {
        Eigen::VectorXd r, z;  // its own: an open CG iteration's vectors stay as they are
    } coarse_;
};

}  // namespace simcore
