#pragma once
// Dynamic integrators of the paper's equation (1): m a + c v + sum F = m g.
// Fixed and held nodes do not move during a step (the caller places held nodes
// between steps). Every step passes through the stability guard.
#include <simcore/tissue/force_model.h>

#include <cstdint>
#include <vector>

namespace simcore {

enum class Integrator : std::uint8_t { ForwardEuler, SymplecticEuler, Rk2, Rk4, ImplicitEuler };

const char* integratorName(Integrator integrator);

struct DynamicsDef {
    Integrator integrator = Integrator::ImplicitEuler;
    double dt_s = 1e-3;                       // step, s
    Vec3 gravity_mm_per_s2{0.0, 0.0, -9810.0};  // scene frame: z up
    // Explicit integrators split a step into substeps no longer than
    // courant x (stability radius / omega_max), omega_max from Gershgorin.
    bool limitStepByGershgorin = true;
    double courant = 0.9;                     // dimensionless, (0, 1]
    bool guard = true;                        // detect non-finite states and energy jumps
    // Rejected if the total energy (kinetic + potential) rises by more than this
    // fraction of the step's mechanical energy scale (a stable damped step never gains).
    double energyJumpTolerance = 0.05;        // dimensionless
    int maxRetries = 4;                       // each retry halves the substep
    int newtonIterations = 10;                // implicit Euler: Newton iterations at most per step
    double newtonTolerance = 1e-12;           // implicit Euler: relative correction to stop at
};

struct StepReport {
    int substeps = 0;   // substeps actually taken
    int retries = 0;    // guard retries
    bool failed = false;
};

class DynamicsSolver {
public:
    DynamicsSolver(const MassSpringTemplate& mesh, const DynamicsDef& def);

    // Advances state by def.dt_s. Events (tears, over-strain, guard) are readable
    // through events() until the next step.
    StepReport step(MassSpringState& state);
    const std::vector<TissueEvent>& events() const { return events_; }

    // Largest explicit substep the Gershgorin bound allows at this state, s
    // (infinity for implicit Euler).
    double maxStableStep(const MassSpringState& state) const;
    // Stability radius of the integrator on the imaginary axis used by the limit:
    // omega dt < radius (symplectic Euler 2, RK4 2 sqrt 2; forward Euler and RK2 are
    // unstable undamped, the limit uses 1 for them and relies on damping and the guard).
    static double stabilityRadius(Integrator integrator);

    double totalEnergy(const MassSpringState& state) const;
    const ForceModel& model() const { return model_; }
    DynamicsDef& def() { return def_; }

private:
    void accelerations(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const MassSpringState& s,
                       std::vector<Vec3>& a);
    bool substep(MassSpringState& s, double h);
    bool implicitEuler(MassSpringState& s, double h);

    ForceModel model_;
    DynamicsDef def_;
    std::vector<TissueEvent> events_;
    std::vector<Vec3> f_, k1x_, k1v_, k2x_, k2v_, k3x_, k3v_, k4x_, k4v_, xt_, vt_;
};

}  // namespace simcore
