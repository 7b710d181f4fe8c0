#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/quasi_static.h>
#include <simcore/tissue/relaxation.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <stdexcept>

namespace simcore {

QuasiStaticSolver::QuasiStaticSolver(const MassSpringTemplate& mesh, const Vec3& gravity)
    : model_(mesh, gravity)
{
}

void QuasiStaticSolver::step(MassSpringState& state, int iterations)
{
    events_.clear();
    prepare(state);
    for (int k = 0; k < iterations; ++k) iterate(state);
    for (auto& v : state.velocities) v.setZero();
    model_.updateStrainEvents(state, events_);
}

struct NewtonSolver::Factor {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    std::vector<int> dof;
    std::vector<std::uint8_t> broken;
    bool analysed = false;
};

NewtonSolver::NewtonSolver(const MassSpringTemplate& mesh, const Vec3& gravity)
    : QuasiStaticSolver(mesh, gravity), factor_(std::make_unique<Factor>())
{
}

NewtonSolver::~NewtonSolver() = default;

void NewtonSolver::iterate(MassSpringState& s)
{
    const auto& m = model_.mesh();
    std::vector<int> dof;
    const int n = freeDofMap(m, s, dof);
    if (n == 0) return;
    std::vector<Vec3> f;
    model_.forces(s.positions, s.broken, f, s.externalForces);
    Eigen::VectorXd g(3 * n);  // gradient of the potential = -f
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
        if (dof[i] >= 0) g.segment<3>(3 * dof[i]) = -f[i];

    auto& fac = *factor_;
    if (!fac.analysed || fac.dof != dof || fac.broken != s.broken) {
        fac.ldlt.analyzePattern(model_.stiffness(s.positions, s.broken, dof, n, true));
        fac.dof = dof;
        fac.broken = s.broken;
        fac.analysed = true;
    }
    Eigen::VectorXd p;
    fac.ldlt.factorize(model_.stiffness(s.positions, s.broken, dof, n, false));
    if (fac.ldlt.info() == Eigen::Success && (fac.ldlt.vectorD().array() > 0.0).all()) p = fac.ldlt.solve(-g);
    if (p.size() == 0 || !p.allFinite() || p.dot(g) >= 0.0) {
        // Indefinite (compressed links) or singular (an untensioned chain has no
        // lateral stiffness): the PSD projection, shifted until it factors.
        Eigen::SparseMatrix<double> k = model_.stiffness(s.positions, s.broken, dof, n, true);
        double diag = 0.0;
        for (int i = 0; i < k.rows(); ++i) diag = std::max(diag, k.coeff(i, i));
        double shift = 0.0;
        for (int attempt = 0; attempt < 8; ++attempt) {
            Eigen::SparseMatrix<double> ks = k;
            if (shift > 0.0)
                for (int i = 0; i < ks.rows(); ++i) ks.coeffRef(i, i) += shift;
            fac.ldlt.factorize(ks);
            if (fac.ldlt.info() == Eigen::Success && (fac.ldlt.vectorD().array() > 0.0).all()) {
                p = fac.ldlt.solve(-g);
                if (p.allFinite()) break;
            }
            shift = shift == 0.0 ? 1e-10 * diag : shift * 100.0;
            p.resize(0);
        }
        if (p.size() == 0) p = -g / std::max(diag, 1e-300);
        // A nearly singular tangent (an untensioned link loaded sideways) gives a huge
        // step: limit every node's move to half the shortest link, a trust radius.
        double longest = 0.0;
        for (int i = 0; i < n; ++i) longest = std::max(longest, p.segment<3>(3 * i).norm());
        const double radius = 0.5 * model_.shortestRestLength();
        if (longest > radius) p *= radius / longest;
    }
    // Backtracking: accept when the energy drops (Armijo) or, near convergence where
    // energy differences sink under round-off, when the residual drops.
    const std::vector<Vec3> x0 = s.positions;
    const double e0 = model_.potentialEnergy(x0, s.broken, s.externalForces);
    const double r0 = g.norm();
    double t = 1.0;
    for (int k = 0; k < 30; ++k, t *= 0.5) {
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0) s.positions[i] = x0[i] + t * p.segment<3>(3 * dof[i]);
        const double e1 = model_.potentialEnergy(s.positions, s.broken, s.externalForces);
        if (e1 <= e0 + 1e-4 * t * p.dot(g)) return;
        if (model_.residual(s).norm < r0) return;
    }
    s.positions = x0;
}

double NewtonSolver::solve(MassSpringState& s, double tolerance, int maxIterations)
{
    double rel = model_.residual(s).relative();
    for (int k = 0; k < maxIterations && rel > tolerance; ++k) {
        iterate(s);
        rel = model_.residual(s).relative();
    }
    return rel;
}

std::unique_ptr<QuasiStaticSolver> makeQuasiStaticSolver(const std::string& name, const MassSpringTemplate& mesh,
                                                         const Vec3& gravity)
{
    if (name == "relaxation") return std::make_unique<RelaxationSolver>(mesh, gravity);
    if (name == "newton-pcg") return std::make_unique<PcgNewtonSolver>(mesh, gravity);
    if (name == "newton-direct") return std::make_unique<NewtonSolver>(mesh, gravity);
    throw std::invalid_argument("unknown quasi-static solver '" + name + "' (relaxation, newton-pcg, newton-direct)");
}

}  // namespace simcore
