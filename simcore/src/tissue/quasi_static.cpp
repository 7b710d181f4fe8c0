#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/quasi_static.h>
#include <simcore/tissue/relaxation.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <stdexcept>

namespace simcore {

namespace {
// What sums of ~1e5 link energies can no longer tell apart.
double energyRoundOff(double e) { return 1e-12 * (std::abs(e) + 1.0); }
}  // namespace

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
    int n = freeDofMap(m, s, dof);
    if (n == 0) return;
    std::vector<Vec3> f;
    model_.forces(s.positions, s.broken, f, s.externalForces);
    Eigen::VectorXd g(3 * n);  // gradient of the potential = -f
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
        if (dof[i] >= 0) g.segment<3>(3 * dof[i]) = -f[i];

    auto& fac = *factor_;
    Eigen::VectorXd p;
    if (factorExact(s, dof, n) && (fac.ldlt.vectorD().array() > 0.0).all()) p = fac.ldlt.solve(-g);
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
        // The residual test lets a step climb towards a saddle; descending, it may only
        // break the energy's round-off tie.
        if (descentOnly_ && e1 > e0 + energyRoundOff(e0)) continue;
        if (model_.residual(s).norm < r0) return;
    }
    s.positions = x0;
}

bool NewtonSolver::factorExact(const MassSpringState& s, std::vector<int>& dof, int& n)
{
    n = freeDofMap(model_.mesh(), s, dof);
    if (n == 0) return false;
    auto& fac = *factor_;
    if (!fac.analysed || fac.dof != dof || fac.broken != s.broken) {
        fac.ldlt.analyzePattern(model_.stiffness(s.positions, s.broken, dof, n, true));
        fac.dof = dof;
        fac.broken = s.broken;
        fac.analysed = true;
    }
    fac.ldlt.factorize(model_.stiffness(s.positions, s.broken, dof, n, false));
    return fac.ldlt.info() == Eigen::Success;
}

int NewtonSolver::negativePivots(const MassSpringState& s)
{
    std::vector<int> dof;
    int n = 0;
    if (!factorExact(s, dof, n)) return n == 0 ? 0 : -1;
    return static_cast<int>((factor_->ldlt.vectorD().array() < 0.0).count());
}

bool NewtonSolver::escapeSaddle(MassSpringState& s, const std::vector<Vec3>& start)
{
    std::vector<int> dof;
    int n = 0;
    if (!factorExact(s, dof, n)) return false;
    auto& ldlt = factor_->ldlt;
    Eigen::Index worst = 0;
    if (ldlt.vectorD().minCoeff(&worst) >= 0.0) return false;
    // P K P^T = L D L^T, so x = P^T L^-T e_i has x^T K x = D_i < 0.
    Eigen::VectorXd e = Eigen::VectorXd::Zero(3 * n);
    e[worst] = 1.0;
    const Eigen::VectorXd y = ldlt.matrixU().solve(e);
    const Eigen::VectorXd x = ldlt.permutationPinv() * y;
    double longest = 0.0;
    for (int i = 0; i < n; ++i) longest = std::max(longest, x.segment<3>(3 * i).norm());
    if (!(longest > 0.0) || !x.allFinite()) return false;
    const auto& m = model_.mesh();
    const std::vector<Vec3> x0 = s.positions;
    const double e0 = model_.potentialEnergy(x0, s.broken, s.externalForces);
    auto energyAt = [&](double a) {
        for (std::size_t i = 0; i < m.nodeCount(); ++i)
            if (dof[i] >= 0) s.positions[i] = x0[i] + a * x.segment<3>(3 * dof[i]);
        return model_.potentialEnergy(s.positions, s.broken, s.externalForces);
    };
    // The side the descent's start lay on: a descent that came to the saddle along its
    // stable manifold was balanced on it only to round-off, and would have fallen the
    // way its start leaned. Without a lean, or if that side does not descend, the side
    // whose walk lowers the energy more.
    double lean = 0.0, away = 0.0;
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
        if (dof[i] >= 0) {
            lean += x.segment<3>(3 * dof[i]).dot(start[i] - x0[i]);
            away += (start[i] - x0[i]).squaredNorm();
        }
    const bool leans = std::abs(lean) > 1e-9 * x.norm() * std::sqrt(away);
    // Walk out on each side doubling the step, from a thousandth of the shortest link to
    // half of it, and keep its lowest point. Not only while the energy falls: where the
    // descent stalled short of the saddle, its remaining gradient first climbs on one side.
    const double unit = 1.0 / longest, radius = 0.5 * model_.shortestRestLength();
    struct Side {
        double a = 0.0, e = 0.0;
    } side[2];
    for (int k = 0; k < 2; ++k) {
        const double sign = k == 0 ? 1.0 : -1.0;
        side[k].e = e0;
        for (double a = 1e-3 * radius; a <= radius * (1.0 + 1e-12); a *= 2.0) {
            const double en = energyAt(sign * a * unit);
            if (en < side[k].e) side[k] = {sign * a * unit, en};
        }
    }
    const auto descends = [&](int k) { return side[k].e < e0 - energyRoundOff(e0); };
    int pick = side[1].e < side[0].e ? 1 : 0;
    if (leans && descends(lean > 0.0 ? 0 : 1)) pick = lean > 0.0 ? 0 : 1;
    if (!descends(pick)) {
        s.positions = x0;
        return false;
    }
    energyAt(side[pick].a);
    return true;
}

double NewtonSolver::solveStable(MassSpringState& s, double tolerance, int maxIterations, int maxEscapes)
{
    struct Descending {
        bool& flag;
        explicit Descending(bool& f) : flag(f) { flag = true; }
        ~Descending() { flag = false; }
    } descending(descentOnly_);
    escapes_ = 0;
    const std::vector<Vec3> start = s.positions;
    double rel = solve(s, tolerance, maxIterations);
    // A descent near a saddle crawls (the projected tangent there is nearly singular
    // along the unstable direction): leave it whether or not it converged.
    int pivots = negativePivots(s);
    for (int round = 0; round < maxEscapes; ++round) {
        if (pivots <= 0 && rel <= tolerance) break;
        if (pivots > 0) {
            if (!escapeSaddle(s, start)) break;
            ++escapes_;
        }
        rel = solve(s, tolerance, maxIterations);
        pivots = negativePivots(s);
    }
    pivotsLeft_ = pivots;
    return rel;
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
