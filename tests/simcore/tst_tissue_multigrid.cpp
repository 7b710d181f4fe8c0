// The geometric multigrid preconditioner (GridMultigrid) on a vessel's rest stiffness:
// it is a symmetric positive definite linear map, conjugate gradients preconditioned by
// it need far fewer iterations than with block Jacobi at a fixed tolerance, the
// solution equals the one preconditioned by the exact sparse Cholesky factor, and
// newton-pcg with it converges to the same grab equilibrium as with the Cholesky one;
// its coarse-grid correction alone removes a smooth error and lowers the predictor's.
#include <simcore/definition_error.h>
#include <simcore/tissue/grid_multigrid.h>
#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/vessel_builder.h>

#include <Eigen/SparseCholesky>
#include <QtTest>

#include <functional>

using namespace simcore;

namespace {

const Vec3 kGravity(0, 0, -9810);

// A vessel of 2,880 nodes (48 rings of 30): three levels; 48 rings keep their odd last
// ring, 30 around is even then odd (15), so every 1-D coarsening case is exercised.
struct Problem {
    BuiltVessel vessel;
    std::vector<int> dof;
    int dofCount = 0;
    Eigen::SparseMatrix<double> k0;
    std::vector<std::uint8_t> active;  // per dof block; 0 on held nodes
    Eigen::VectorXd b;
};

Problem makeProblem()
{
    VesselDef d = defaultVesselDef();
    d.rings = 48;
    d.nodesPerRing = 30;
    d.clampStart = d.clampEnd = true;
    Problem p;
    p.vessel = buildVessel(d);
    const auto& mesh = p.vessel.mesh;
    MassSpringState rest = restState(mesh);
    p.dofCount = freeDofMap(mesh, rest, p.dof);
    ForceModel model(mesh, kGravity);
    p.k0 = model.stiffness(rest.positions, rest.broken, p.dof, p.dofCount, true);
    p.active.assign(p.dofCount, 1);
    const auto& L = p.vessel.layout;
    for (int k : {0, 1, 29}) p.active[p.dof[L.node(0, 24, k)]] = 0;
    // A smooth load plus a rough one, zero on the held blocks.
    p.b.resize(3 * p.dofCount);
    for (int i = 0; i < p.b.size(); ++i) p.b[i] = std::sin(0.001 * i) + 0.3 * std::cos(1.7 * i);
    for (int a = 0; a < p.dofCount; ++a)
        if (!p.active[a]) p.b.segment<3>(3 * a).setZero();
    return p;
}

// The held blocks become identity rows and columns (the system the solver sees).
Eigen::SparseMatrix<double> masked(const Problem& p)
{
    Eigen::SparseMatrix<double> a = p.k0;
    for (int col = 0; col < a.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it)
            if (!p.active[it.row() / 3] || !p.active[col / 3]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
    a.prune(0.0);
    return a;
}

using Preconditioner = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;

// Plain PCG from x = 0 to ||r|| <= tol ||b||; returns the iterations taken.
int pcg(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, const Preconditioner& m, double tol,
        Eigen::VectorXd& x, int maxIterations = 20000)
{
    x.setZero(b.size());
    Eigen::VectorXd r = b, z, d, q;
    m(r, z);
    d = z;
    double rz = r.dot(z);
    for (int k = 1; k <= maxIterations; ++k) {
        q = a * d;
        const double alpha = rz / d.dot(q);
        x += alpha * d;
        r -= alpha * q;
        if (r.norm() <= tol * b.norm()) return k;
        m(r, z);
        const double rzNew = r.dot(z);
        d = z + (rzNew / rz) * d;
        rz = rzNew;
    }
    return maxIterations + 1;
}

// Two fixed vectors, zero on the held dofs, and the preconditioner applied to them.
struct Probe {
    Eigen::VectorXd u, v, mu, mv;
};

// PCG needs M symmetric and positive on the free dofs and zero on the held ones.
void checkSymmetricPositive(const GridMultigrid& mg, const Problem& p, Probe& q)
{
    q.u.resize(p.b.size());
    q.v.resize(p.b.size());
    for (int i = 0; i < q.u.size(); ++i) {
        q.u[i] = std::cos(0.37 * i) * (p.active[i / 3] ? 1.0 : 0.0);
        q.v[i] = std::sin(0.011 * i + 0.2) * (p.active[i / 3] ? 1.0 : 0.0);
    }
    mg.apply(q.u, q.mu);
    mg.apply(q.v, q.mv);
    const double uv = q.u.dot(q.mv), vu = q.v.dot(q.mu);
    qInfo("u.Mv %.15e, v.Mu %.15e", uv, vu);
    QVERIFY(std::abs(uv - vu) <= 1e-10 * std::sqrt(q.u.dot(q.mu) * q.v.dot(q.mv)));
    QVERIFY(q.u.dot(q.mu) > 0.0 && q.v.dot(q.mv) > 0.0);
    for (int a = 0; a < p.dofCount; ++a)
        if (!p.active[a]) QCOMPARE(q.mu.segment<3>(3 * a).norm(), 0.0);
}

// A grab of 3 outer nodes by 0.1 mm at mid-length, and its equilibrium: newton-direct
// converged to a relative residual of 1e-10.
struct Grab {
    MassSpringState start, reference;
    double referenceResidual = 1.0;
    // Max node distance to the reference, as a fraction of the 0.1 mm grab.
    double error(const MassSpringState& s) const
    {
        double e = 0.0;
        for (std::size_t i = 0; i < s.positions.size(); ++i)
            e = std::max(e, (s.positions[i] - reference.positions[i]).norm());
        return e / 0.1;
    }
};

Grab makeGrab(const Problem& p)
{
    Grab g;
    g.start = restState(p.vessel.mesh);
    for (int k : {0, 1, 29}) {
        const int a = p.vessel.layout.node(0, 24, k);
        g.start.held[a] = 1;
        g.start.positions[a] += Vec3(0, 0, 0.1);
    }
    g.reference = g.start;
    NewtonSolver direct(p.vessel.mesh, kGravity);
    g.referenceResidual = direct.solve(g.reference, 1e-10, 50);
    return g;
}

}  // namespace

class TstTissueMultigrid : public QObject {
    Q_OBJECT
private slots:
    void hierarchy();
    void symmetricPositiveDefinite();
    void fewerIterationsSameSolution();
    void newtonPcgReachesReference();
    void refusesBadInput();
    void floatingVesselStillPreconditions();
    void fineActiveKeepsHierarchy();
    void coarseCorrectionIsTheSmoothPart();
    void coarseCorrectionLowersThePredictorsError();
};

void TstTissueMultigrid::hierarchy()
{
    const Problem p = makeProblem();
    GridMultigrid mg(p.vessel.mesh.grid, p.dof, p.dofCount);
    mg.setOperator(p.k0, p.active);
    // 2 x 48 x 30 grid (2 x 46 x 30 dof blocks, the end rings clamped), then 2 x 25 x 15
    // and 2 x 13 x 8 (at most coarsestNodes = 400: factored).
    const std::vector<int> expected{2 * 46 * 30, 2 * 25 * 15, 2 * 13 * 8};
    QCOMPARE(mg.levelSizes(), expected);
}

void TstTissueMultigrid::symmetricPositiveDefinite()
{
    const Problem p = makeProblem();
    GridMultigrid mg(p.vessel.mesh.grid, p.dof, p.dofCount);
    mg.setOperator(p.k0, p.active);
    Probe q;
    checkSymmetricPositive(mg, p, q);
    if (QTest::currentTestFailed()) return;
    // Linear: M(2u + v) = 2 Mu + Mv.
    Eigen::VectorXd w;
    mg.apply(2.0 * q.u + q.v, w);
    QVERIFY((w - 2.0 * q.mu - q.mv).norm() <= 1e-12 * w.norm());
}

void TstTissueMultigrid::fewerIterationsSameSolution()
{
    const Problem p = makeProblem();
    const Eigen::SparseMatrix<double> a = masked(p);
    const double tol = 1e-8;

    // Block Jacobi (the 3x3 node blocks).
    std::vector<Eigen::Matrix3d> dinv(p.dofCount);
    for (int n = 0; n < p.dofCount; ++n) dinv[n] = Eigen::Matrix3d(a.block(3 * n, 3 * n, 3, 3)).inverse();
    auto jacobi = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
        z.resize(r.size());
        for (int n = 0; n < p.dofCount; ++n) z.segment<3>(3 * n) = dinv[n] * r.segment<3>(3 * n);
    };
    GridMultigrid mg(p.vessel.mesh.grid, p.dof, p.dofCount);
    mg.setOperator(p.k0, p.active);
    auto vcycle = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { mg.apply(r, z); };
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(a);
    QCOMPARE(llt.info(), Eigen::Success);
    auto cholesky = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = llt.solve(r); };

    Eigen::VectorXd xj, xm, xc;
    const int nj = pcg(a, p.b, jacobi, tol, xj), nm = pcg(a, p.b, vcycle, tol, xm), nc = pcg(a, p.b, cholesky, tol, xc);
    const double errM = (xm - xc).norm() / xc.norm(), errJ = (xj - xc).norm() / xc.norm();
    qInfo("PCG to %.0e: block Jacobi %d iterations, multigrid %d (%.1fx fewer), Cholesky %d; |x_mg - x_chol| / |x| = %.2e, "
          "Jacobi %.2e",
          tol, nj, nm, double(nj) / nm, nc, errM, errJ);
    // Measured 2026-12-13: block Jacobi 737 iterations, multigrid 38 (19.4x fewer); the
    // factor grows with the mesh (Jacobi's count grows with the grid's diameter, the
    // V-cycle's hardly).
    QVERIFY2(nm * 10 <= nj, qPrintable(QString("multigrid %1 vs Jacobi %2").arg(nm).arg(nj)));
    QVERIFY(nc <= 2);
    // Measured 1.3e-10 (the stiffness's condition number amplifies the 1e-8 residual).
    QVERIFY2(errM < 1e-7, qPrintable(QString("error %1").arg(errM)));
}

void TstTissueMultigrid::newtonPcgReachesReference()
{
    // A grab of 3 outer nodes by 0.1 mm on the same vessel: newton-pcg with either
    // preconditioner, against newton-direct converged to a relative residual of 1e-10.
    const Problem p = makeProblem();
    const auto& mesh = p.vessel.mesh;
    const Grab g = makeGrab(p);
    const MassSpringState& s0 = g.start;
    QVERIFY(g.referenceResidual <= 1e-10);
    double errs[3];
    for (int c = 0; c < 3; ++c) {
        PcgNewtonDef def;
        def.preconditioner = c == 0 ? PcgPreconditioner::RestCholesky : PcgPreconditioner::Multigrid;
        def.keepHierarchy = c == 2;
        def.cgIterations = 20;
        def.cgTolerance = 1e-4;
        PcgNewtonSolver solver(mesh, kGravity, def);
        QCOMPARE(solver.effectivePreconditioner(), def.preconditioner);
        MassSpringState s = s0;
        solver.step(s, 25);
        errs[c] = g.error(s);
    }
    qInfo("after 25 Newton iterations: Cholesky %.2e, multigrid %.2e, multigrid keeping its hierarchy %.2e of delta",
          errs[0], errs[1], errs[2]);
    QVERIFY2(errs[0] < 1e-8 && errs[1] < 1e-8 && errs[2] < 1e-8,
             qPrintable(QString("%1 %2 %3").arg(errs[0]).arg(errs[1]).arg(errs[2])));
}

void TstTissueMultigrid::refusesBadInput()
{
    const Problem p = makeProblem();
    NodeGrid wrong = p.vessel.mesh.grid;
    wrong.rings -= 1;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, GridMultigrid(wrong, p.dof, p.dofCount));
    GridMultigrid mg(p.vessel.mesh.grid, p.dof, p.dofCount);
    Eigen::VectorXd z;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, mg.apply(p.b, z));  // no operator yet
    QVERIFY_THROWS_EXCEPTION(DefinitionError, mg.setOperator(Eigen::SparseMatrix<double>(3, 3), {}));
    MassSpringTemplate t = p.vessel.mesh;
    t.grid.around += 1;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(t));
    // Without a grid the solver falls back to the Cholesky preconditioner.
    t.grid = NodeGrid{};
    PcgNewtonDef def;
    def.preconditioner = PcgPreconditioner::Multigrid;
    PcgNewtonSolver solver(t, kGravity, def);
    QCOMPARE(solver.effectivePreconditioner(), PcgPreconditioner::RestCholesky);
}

void TstTissueMultigrid::floatingVesselStillPreconditions()
{
    // No clamp and nothing held: the rest stiffness is singular (rigid motions); the
    // coarsest level is shifted and the V-cycle stays positive, so newton-pcg with the
    // default preconditioner still holds a grab (the runtime may build such a vessel).
    VesselDef d = defaultVesselDef();
    d.rings = 48;
    d.nodesPerRing = 30;
    d.clampStart = d.clampEnd = false;
    const BuiltVessel v = buildVessel(d);
    MassSpringState rest = restState(v.mesh);
    std::vector<int> dof;
    const int n = freeDofMap(v.mesh, rest, dof);
    ForceModel model(v.mesh, kGravity);
    GridMultigrid mg(v.mesh.grid, dof, n);
    mg.setOperator(model.stiffness(rest.positions, rest.broken, dof, n, true), {});
    Eigen::VectorXd u(3 * n), mu;
    for (int i = 0; i < u.size(); ++i) u[i] = std::cos(0.37 * i);
    mg.apply(u, mu);
    QVERIFY(mu.allFinite() && u.dot(mu) > 0.0);
    PcgNewtonSolver solver(v.mesh, kGravity);
    QCOMPARE(solver.effectivePreconditioner(), PcgPreconditioner::Multigrid);
    MassSpringState s = rest;
    const int a = v.layout.node(0, 24, 0);
    s.held[a] = 1;
    s.positions[a] += Vec3(0, 0, 0.05);
    solver.step(s, 5);
    for (const Vec3& x : s.positions) QVERIFY(x.allFinite());
}


void TstTissueMultigrid::fineActiveKeepsHierarchy()
{
    // Coarse levels built with nothing held, the held blocks masked at the finest level
    // only (setFineActive): still a symmetric positive definite map that is zero on the
    // held blocks, and PCG with it reaches the masked system's solution.
    const Problem p = makeProblem();
    const auto& mesh = p.vessel.mesh;
    MassSpringState rest = restState(mesh);
    ForceModel model(mesh, kGravity);
    std::vector<Eigen::Matrix3d> blocks;
    model.linkBlocks(rest.positions, rest.broken, blocks);
    std::vector<std::array<int, 2>> linkDofs(mesh.linkCount());
    for (std::size_t l = 0; l < linkDofs.size(); ++l) linkDofs[l] = {p.dof[mesh.links[l][0]], p.dof[mesh.links[l][1]]};
    GridMultigrid mg(mesh.grid, p.dof, p.dofCount);
    mg.setFineLinks(linkDofs);
    mg.setOperator(p.k0, std::vector<std::uint8_t>(p.dofCount, 1));
    mg.setFineActive(p.active);
    mg.setFineBlocks(blocks);

    Probe q;
    checkSymmetricPositive(mg, p, q);
    if (QTest::currentTestFailed()) return;

    const Eigen::SparseMatrix<double> a = masked(p);
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(a);
    const Eigen::VectorXd xc = llt.solve(p.b);
    GridMultigrid rebuilt(mesh.grid, p.dof, p.dofCount);
    rebuilt.setOperator(p.k0, p.active);
    Eigen::VectorXd xk, xr;
    const int nk = pcg(a, p.b, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { mg.apply(r, z); }, 1e-8, xk);
    const int nr = pcg(a, p.b, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { rebuilt.apply(r, z); }, 1e-8, xr);
    const double err = (xk - xc).norm() / xc.norm();
    qInfo("PCG to 1e-8: hierarchy kept %d iterations, rebuilt for the held set %d; |x - x_chol| / |x| = %.2e", nk, nr, err);
    QVERIFY2(err < 1e-7, qPrintable(QString("error %1").arg(err)));
    // Three held nodes: the kept hierarchy costs at most a few more iterations.
    QVERIFY2(nk <= 2 * nr, qPrintable(QString("kept %1 vs rebuilt %2").arg(nk).arg(nr)));
}

void TstTissueMultigrid::coarseCorrectionIsTheSmoothPart()
{
    const Problem p = makeProblem();
    GridMultigrid mg(p.vessel.mesh.grid, p.dof, p.dofCount);
    mg.setOperator(p.k0, p.active);
    const Eigen::SparseMatrix<double> a = masked(p);
    // A symmetric positive semi-definite linear map, zero on the held blocks.
    Probe q;
    checkSymmetricPositive(mg, p, q);
    if (QTest::currentTestFailed()) return;
    Eigen::VectorXd cu, cv;
    mg.applyCoarse(q.u, cu);
    mg.applyCoarse(q.v, cv);
    const double uv = q.u.dot(cv), vu = q.v.dot(cu);
    QVERIFY(std::abs(uv - vu) <= 1e-10 * std::sqrt(q.u.dot(cu) * q.v.dot(cv)));
    QVERIFY(q.u.dot(cu) >= 0.0 && q.v.dot(cv) >= 0.0);
    for (int b = 0; b < p.dofCount; ++b)
        if (!p.active[b]) QCOMPARE(cu.segment<3>(3 * b).norm(), 0.0);
    // Energy norm of the error left after one correction z of r = A e, relative to e's.
    auto left = [&](const Eigen::VectorXd& e, bool coarse) {
        const Eigen::VectorXd r = a * e;
        Eigen::VectorXd z;
        if (coarse) mg.applyCoarse(r, z);
        else mg.apply(r, z);
        const Eigen::VectorXd d = e - z;
        return std::sqrt(d.dot(a * d) / e.dot(r));
    };
    // A smooth error (the vessel bowed sideways, half a sine along its length) and a
    // rough one (neighbouring nodes of a ring in opposite directions).
    const auto& rest = p.vessel.mesh.restPositions;
    double x0 = 1e300, x1 = -1e300;  // the vessel's axis is x
    for (const Vec3& x : rest) x0 = std::min(x0, x.x()), x1 = std::max(x1, x.x());
    Eigen::VectorXd smooth = Eigen::VectorXd::Zero(3 * p.dofCount), rough = smooth;
    const auto& L = p.vessel.layout;
    for (int layer = 0; layer < 2; ++layer)
        for (int ring = 0; ring < 48; ++ring)
            for (int k = 0; k < 30; ++k) {
                const int n = L.node(layer, ring, k), b = p.dof[n];
                if (b < 0 || !p.active[b]) continue;
                smooth[3 * b + 1] = std::sin(M_PI * (rest[n].x() - x0) / (x1 - x0));
                rough[3 * b] = (k % 2 ? 1.0 : -1.0) * 0.01;
            }
    const double smoothCoarse = left(smooth, true), smoothFull = left(smooth, false);
    const double roughCoarse = left(rough, true), roughFull = left(rough, false);
    qInfo("energy norm of the error left: smooth %.3f (coarse correction) %.3f (V-cycle); rough %.3f / %.3f", smoothCoarse,
          smoothFull, roughCoarse, roughFull);
    // Measured 0.092 / 0.249 and 1.000 / 0.020: the coarse correction removes most of a
    // smooth error (more of it than a whole V-cycle does) and none of a rough one, which
    // is the finest smoothing's part.
    QVERIFY(smoothCoarse < 0.2);
    QVERIFY(roughCoarse > 0.95 && roughFull < 0.1);
}

void TstTissueMultigrid::coarseCorrectionLowersThePredictorsError()
{
    // The same grab, reached in one frame from the rest shape.
    const Problem p = makeProblem();
    const Grab g = makeGrab(p);
    QVERIFY(g.referenceResidual <= 1e-10);
    PcgNewtonSolver solver(p.vessel.mesh, kGravity);
    MassSpringState s = restState(p.vessel.mesh);
    solver.resetWarmStart(s);
    s.held = g.start.held;
    s.positions = g.start.positions;
    solver.prepare(s);  // the predictor: the rest stiffness's linear response
    const MassSpringState predicted = s;
    const double e0 = g.error(s), energy0 = solver.model().potentialEnergy(s.positions, s.broken);
    QVERIFY(solver.coarseCorrection(s));
    const double e1 = g.error(s), energy1 = solver.model().potentialEnergy(s.positions, s.broken);
    qInfo("max error: predictor %.4f, after a coarse correction %.4f of delta; energy %.6f -> %.6f nJ", e0, e1, energy0, energy1);
    // Measured 0.0907 -> 0.0629 of delta, 41.71 -> 39.78 nJ.
    QVERIFY2(e1 < 0.75 * e0, qPrintable(QString("%1 -> %2").arg(e0).arg(e1)));
    QVERIFY(energy1 < energy0);
    for (std::size_t a = 0; a < s.positions.size(); ++a)
        if (s.held[a]) QCOMPARE(s.positions[a], g.start.positions[a]);
    // Without a multigrid there is no coarse space: nothing is done.
    PcgNewtonDef cholesky;
    cholesky.preconditioner = PcgPreconditioner::RestCholesky;
    PcgNewtonSolver other(p.vessel.mesh, kGravity, cholesky);
    MassSpringState t = predicted;
    QVERIFY(!other.coarseCorrection(t));
    QCOMPARE(t.positions, predicted.positions);
}

QTEST_GUILESS_MAIN(TstTissueMultigrid)
#include "tst_tissue_multigrid.moc"
