#include <simcore/tissue/dynamics.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace simcore {

const char* integratorName(Integrator integrator)
{
    switch (integrator) {
    case Integrator::ForwardEuler: return "forward-euler";
    case Integrator::SymplecticEuler: return "symplectic-euler";
    case Integrator::Rk2: return "rk2";
    case Integrator::Rk4: return "rk4";
    case Integrator::ImplicitEuler: return "implicit-euler";
    }
    return "?";
}

DynamicsSolver::DynamicsSolver(const MassSpringTemplate& mesh, const DynamicsDef& def)
    : model_(mesh, def.gravity_mm_per_s2), def_(def)
{
}

double DynamicsSolver::stabilityRadius(Integrator integrator)
{
    switch (integrator) {
    case Integrator::SymplecticEuler: return 2.0;
    case Integrator::Rk4: return 2.0 * std::numbers::sqrt2;
    case Integrator::ForwardEuler:
    case Integrator::Rk2: return 1.0;
    case Integrator::ImplicitEuler: return std::numeric_limits<double>::infinity();
    }
    return 1.0;
}

double DynamicsSolver::maxStableStep(const MassSpringState& s) const
{
    if (def_.integrator == Integrator::ImplicitEuler) return std::numeric_limits<double>::infinity();
    double w = model_.gershgorinOmegaMax(s);
    // Damping adds the real eigenvalue -c/m: bounded by the largest c/m.
    double cm = 0.0;
    const auto& m = model_.mesh();
    for (std::size_t a = 0; a < m.nodeCount(); ++a) cm = std::max(cm, m.damping[a] / m.masses[a]);
    w = std::max(w, cm);
    if (w <= 0.0) return std::numeric_limits<double>::infinity();
    return def_.courant * stabilityRadius(def_.integrator) / w;
}

double DynamicsSolver::totalEnergy(const MassSpringState& s) const
{
    return model_.kineticEnergy(s.velocities) + model_.potentialEnergy(s.positions, s.broken, s.externalForces);
}

void DynamicsSolver::accelerations(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const MassSpringState& s,
                                   std::vector<Vec3>& a)
{
    const auto& m = model_.mesh();
    model_.forces(x, s.broken, f_, s.externalForces);
    a.resize(m.nodeCount());
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
        a[i] = s.constrained(m, i) ? Vec3::Zero().eval() : ((f_[i] - m.damping[i] * v[i]) / m.masses[i]).eval();
}

bool DynamicsSolver::implicitEuler(MassSpringState& s, double h)
{
    // Solve g(v') = M (v' - v) - h F(x + h v', v') = 0 for v' by Newton:
    // (M + h C + h^2 K) dv = -g.
    const auto& m = model_.mesh();
    std::vector<int> dof;
    const int n = freeDofMap(m, s, dof);
    if (n == 0) return true;
    const std::vector<Vec3> v0 = s.velocities;
    std::vector<Vec3> vn = v0, x = s.positions;
    Eigen::VectorXd g(3 * n);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    bool project = false;
    for (int it = 0; it < def_.newtonIterations; ++it) {
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0) x[i] = s.positions[i] + h * vn[i];
        model_.forces(x, s.broken, f_, s.externalForces);
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0)
                g.segment<3>(3 * dof[i]) = m.masses[i] * (vn[i] - v0[i]) - h * (f_[i] - m.damping[i] * vn[i]);
        Eigen::SparseMatrix<double> a = model_.stiffness(x, s.broken, dof, n, project);
        a *= h * h;
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0)
                for (int r = 0; r < 3; ++r) a.coeffRef(3 * dof[i] + r, 3 * dof[i] + r) += m.masses[i] + h * m.damping[i];
        ldlt.compute(a);
        if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() <= 0.0).any()) {
            if (project) return false;
            project = true;  // compressed links made the exact Jacobian indefinite
            --it;
            continue;
        }
        const Eigen::VectorXd dv = ldlt.solve(-g);
        double vmax = 0.0, dmax = 0.0;
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0) {
                vn[i] += dv.segment<3>(3 * dof[i]);
                vmax = std::max(vmax, vn[i].norm());
                dmax = std::max(dmax, dv.segment<3>(3 * dof[i]).norm());
            }
        if (!std::isfinite(dmax)) return false;
        if (dmax <= def_.newtonTolerance * std::max(vmax, 1e-300)) break;
    }
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
        if (dof[i] >= 0) {
            s.velocities[i] = vn[i];
            s.positions[i] += h * vn[i];
        } else {
            s.velocities[i].setZero();
        }
    return true;
}

bool DynamicsSolver::substep(MassSpringState& s, double h)
{
    auto& x = s.positions;
    auto& v = s.velocities;
    const std::size_t n = x.size();
    auto axpy = [n](std::vector<Vec3>& out, const std::vector<Vec3>& base, double c, const std::vector<Vec3>& d) {
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = base[i] + c * d[i];
    };
    switch (def_.integrator) {
    case Integrator::ForwardEuler:
        accelerations(x, v, s, k1v_);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += h * v[i];
            v[i] += h * k1v_[i];
        }
        break;
    case Integrator::SymplecticEuler:
        accelerations(x, v, s, k1v_);
        for (std::size_t i = 0; i < n; ++i) {
            v[i] += h * k1v_[i];
            x[i] += h * v[i];
        }
        break;
    case Integrator::Rk2:
        accelerations(x, v, s, k1v_);
        axpy(xt_, x, 0.5 * h, v);
        axpy(vt_, v, 0.5 * h, k1v_);
        accelerations(xt_, vt_, s, k2v_);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += h * vt_[i];
            v[i] += h * k2v_[i];
        }
        break;
    case Integrator::Rk4:
        k1x_ = v;
        accelerations(x, v, s, k1v_);
        axpy(xt_, x, 0.5 * h, k1x_);
        axpy(vt_, v, 0.5 * h, k1v_);
        k2x_ = vt_;
        accelerations(xt_, vt_, s, k2v_);
        axpy(xt_, x, 0.5 * h, k2x_);
        axpy(vt_, v, 0.5 * h, k2v_);
        k3x_ = vt_;
        accelerations(xt_, vt_, s, k3v_);
        axpy(xt_, x, h, k3x_);
        axpy(vt_, v, h, k3v_);
        k4x_ = vt_;
        accelerations(xt_, vt_, s, k4v_);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += (h / 6.0) * (k1x_[i] + 2.0 * k2x_[i] + 2.0 * k3x_[i] + k4x_[i]);
            v[i] += (h / 6.0) * (k1v_[i] + 2.0 * k2v_[i] + 2.0 * k3v_[i] + k4v_[i]);
        }
        break;
    case Integrator::ImplicitEuler:
        return implicitEuler(s, h);
    }
    return true;
}

StepReport DynamicsSolver::step(MassSpringState& s)
{
    events_.clear();
    StepReport rep;
    const MassSpringState start = s;
    int count = 1;
    if (def_.limitStepByGershgorin) {
        const double hmax = maxStableStep(s);
        if (def_.dt_s > hmax) count = static_cast<int>(std::ceil(def_.dt_s / hmax));
    }
    // A stable step of a damped system with still constraints never gains energy;
    // the tolerance is a fraction of the mechanical energy present (kinetic + elastic).
    const double e0 = def_.guard ? totalEnergy(s) : 0.0;
    const double scale = def_.guard ? model_.kineticEnergy(s.velocities) + model_.elasticEnergy(s.positions, s.broken) : 0.0;
    for (int attempt = 0;; ++attempt) {
        bool ok = true;
        const double h = def_.dt_s / count;
        for (int k = 0; k < count && ok; ++k) ok = substep(s, h);
        if (def_.guard && ok) {
            for (const Vec3& p : s.positions) ok = ok && p.allFinite();
            for (const Vec3& v : s.velocities) ok = ok && v.allFinite();
            if (ok) ok = totalEnergy(s) - e0 <= def_.energyJumpTolerance * scale + 1e-12 * (1.0 + std::abs(e0));
        }
        rep.substeps = count;
        if (ok || !def_.guard) break;
        s = start;
        if (attempt >= def_.maxRetries) {
            rep.failed = true;
            rep.retries = attempt;
            for (auto& v : s.velocities) v.setZero();
            events_.push_back({TissueEvent::Kind::StepFailed, -1, 0.0, attempt});
            return rep;
        }
        rep.retries = attempt + 1;
        count *= 2;
    }
    if (rep.retries > 0) events_.push_back({TissueEvent::Kind::StepRetried, -1, 0.0, rep.retries});
    model_.updateStrainEvents(s, events_);
    return rep;
}

}  // namespace simcore
