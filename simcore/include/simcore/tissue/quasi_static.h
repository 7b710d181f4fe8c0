#pragma once
// Quasi-static solvers of the paper's equation (2): sum_j F_ij + m_i g = 0 at every
// free node, the fixed and held nodes prescribed. Each frame the caller places the
// held nodes, then step() runs a fixed number of work units (iterations, never
// wall-clock time) so that the result is deterministic.
#include <simcore/tissue/force_model.h>

#include <memory>
#include <string>
#include <vector>

namespace simcore {

class QuasiStaticSolver {
public:
    QuasiStaticSolver(const MassSpringTemplate& mesh, const Vec3& gravity_mm_per_s2);
    virtual ~QuasiStaticSolver() = default;
    QuasiStaticSolver(const QuasiStaticSolver&) = delete;
    QuasiStaticSolver& operator=(const QuasiStaticSolver&) = delete;

    virtual std::string name() const = 0;
    // Frame set-up after the caller moved held nodes (or changed which are held):
    // caches that depend on the constraint set are rebuilt here, and a solver may
    // warm-start the free nodes (a predictor).
    virtual void prepare(MassSpringState& state) = 0;
    // One unit of work: a sweep (relaxation) or a Newton iteration (global solvers).
    virtual void iterate(MassSpringState& state) = 0;

    // prepare + `iterations` work units + tear/over-strain detection. Velocities are
    // zeroed (quasi-static: no inertia). Events are readable until the next step.
    void step(MassSpringState& state, int iterations);
    const std::vector<TissueEvent>& events() const { return events_; }
    const ForceModel& model() const { return model_; }

protected:
    ForceModel model_;
    std::vector<TissueEvent> events_;
};

// Damped Newton with a sparse direct factorisation of the exact stiffness (falls back
// to the positive semi-definite projection when the exact one is indefinite), and a
// backtracking line search on the potential energy. The converged reference.
class NewtonSolver final : public QuasiStaticSolver {
public:
    NewtonSolver(const MassSpringTemplate& mesh, const Vec3& gravity_mm_per_s2);
    ~NewtonSolver() override;
    std::string name() const override { return "newton-direct"; }
    void prepare(MassSpringState&) override {}
    void iterate(MassSpringState& state) override;
    // Iterates until the relative residual is <= tolerance (or maxIterations);
    // returns the relative residual reached.
    double solve(MassSpringState& state, double tolerance, int maxIterations);
    // Like solve(), but to a stable equilibrium, a local minimum of the potential
    // energy. solve() accepts a step that lowers the residual alone, so near a buckling
    // wall it can converge to a saddle point, which no physical (energy-losing) process
    // comes to rest on. Here a step must lower the energy, up to its round-off; a
    // point whose exact stiffness has negative pivots (converged or where the descent
    // stalled) is left along its most negative direction, to the side the state it
    // started from lay on (else the side that lowers the energy more), and the descent
    // starts again; at most maxEscapes rounds. Returns the relative residual reached.
    double solveStable(MassSpringState& state, double tolerance, int maxIterations, int maxEscapes = 8);
    // Negative pivots of the exact stiffness's LDLT on the free nodes: by Sylvester's
    // law of inertia the number of unstable directions at this state (0 at a strict
    // minimum). Escapes made by the last solveStable(), and the negative pivots at the
    // state it returned (-1: the factorisation failed).
    int negativePivots(const MassSpringState& state);
    int escapes() const { return escapes_; }
    int pivotsLeft() const { return pivotsLeft_; }

private:
    struct Factor;  // symbolic analysis reused while the free set and links stay the same
    // Factorises the exact stiffness at state into factor_ (dof filled); false when
    // there is nothing free or the factorisation failed.
    bool factorExact(const MassSpringState& state, std::vector<int>& dof, int& n);
    // Moves state along the exact stiffness's most negative pivot direction, to the
    // side the descent's start lay on (else the one that lowers the energy more), to
    // the lowest energy found; false when that side does not lower it.
    bool escapeSaddle(MassSpringState& state, const std::vector<Vec3>& start);
    std::unique_ptr<Factor> factor_;
    bool descentOnly_ = false;
    int escapes_ = 0;
    int pivotsLeft_ = 0;
};

// The solvers by name: "relaxation", "newton-pcg" (default), "newton-direct".
std::unique_ptr<QuasiStaticSolver> makeQuasiStaticSolver(const std::string& name, const MassSpringTemplate& mesh,
                                                         const Vec3& gravity_mm_per_s2);

}  // namespace simcore
