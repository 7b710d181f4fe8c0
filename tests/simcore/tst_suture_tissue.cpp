// Coupling with the tissue through plain data: a pierce is anchored to a
// vessel surface triangle by barycentric weights and follows it; a thread pulled
// on both sides of a wall pulls the vessel (forces on the face's nodes, applied
// here by a damped quasi-static relaxation of the test's own); tightening a stitch
// through two vessels draws them together.
#include <simcore/suture/suture.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <cmath>

using namespace simcore;

class TstSutureTissue : public QObject {
    Q_OBJECT
private slots:
    void anchorFollowsDeformingTriangle();
    void pullOnBothSidesDeformsVessel();
    void tighteningStitchDrawsVesselsTogether();
};

namespace {

VesselDef smallVessel()
{
    VesselDef d = defaultVesselDef();
    d.length_mm = 2.0;
    d.rings = 8;
    d.nodesPerRing = 12;
    d.origin = {-2.0, 0.0, 0.0};
    return d;
}

// Outer-wall triangle whose centroid is highest and closest to x.
std::array<std::int32_t, 3> topTriangle(const BuiltVessel& v, const std::vector<Vec3>& x, double at)
{
    int best = 0;
    double score = -1e9;
    for (int t = 0; t < int(v.mesh.triangles.size()); ++t) {
        if (v.mesh.triangleTags[t] != SurfaceTag::Outer) continue;
        const auto& tr = v.mesh.triangles[t];
        const Vec3 c = (x[tr[0]] + x[tr[1]] + x[tr[2]]) / 3.0;
        const double sc = c.z() - 2.0 * std::abs(c.x() - at);
        if (sc > score) score = sc, best = t;
    }
    return v.mesh.triangles[best];
}

// Link forces of the mass-spring template (the tissue solver's law, restated).
void springForces(const MassSpringTemplate& m, const std::vector<Vec3>& x, std::vector<Vec3>& f)
{
    for (std::size_t l = 0; l < m.links.size(); ++l) {
        const int i = m.links[l][0], j = m.links[l][1];
        const Vec3 d = x[j] - x[i];
        const double len = d.norm(), l0 = m.restLengths[l];
        const auto& law = m.laws[m.linkLaw[l]];
        const double eps = (len - l0) / l0;
        double k = law.k0 * m.linkScale[l];
        if (law.kind == StiffnessLaw::Kind::Exponential) k *= std::exp(law.stiffening * std::max(eps, 0.0));
        const Vec3 fi = k * (len - l0) * d / len;
        f[i] += fi;
        f[j] -= fi;
    }
}

// One damped quasi-static relaxation sweep x += alpha f on the free nodes.
// Returns the largest force on a free node.
double relax(const MassSpringTemplate& m, std::vector<Vec3>& x, const std::vector<TissueForce>& ext, int surface, double alpha)
{
    std::vector<Vec3> f(x.size(), Vec3::Zero());
    springForces(m, x, f);
    for (const auto& e : ext)
        if (e.surface == surface) f[e.node] += e.force_uN;
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (m.fixed[i]) continue;
        x[i] += alpha * f[i];
        worst = std::max(worst, f[i].norm());
    }
    return worst;
}

}  // namespace

void TstSutureTissue::anchorFollowsDeformingTriangle()
{
    const BuiltVessel v = buildVessel(smallVessel());
    MassSpringState st = restState(v.mesh);
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    s.setSurface(0, {&st.positions, &v.mesh.triangles, false});
    const auto tri = topTriangle(v, st.positions, -0.2);
    const Vec3 bary(0.2, 0.3, 0.5);
    const double sp = s.swageArc(0) + 6.0;
    const int p = s.pierce(0, sp, {0, tri, bary});
    // Forceps on both sides with slack, so the thread follows the wall freely.
    const Vec3 hole = s.constraint(p).point;
    s.grasp(0, sp - 3.0, hole + Vec3(-2.0, 0, 1.0));
    s.grasp(0, sp + 3.0, hole + Vec3(2.0, 0, 1.0));
    for (int k = 0; k < 50; ++k) {
        // Move and deform the triangle by hand.
        st.positions[tri[0]] += Vec3(0.002, 0.001, 0.004);
        st.positions[tri[1]] += Vec3(-0.001, 0.003, 0.002);
        st.positions[tri[2]] += Vec3(0.003, -0.002, 0.005);
        s.step(1e-3);
        const Vec3 expect = bary[0] * st.positions[tri[0]] + bary[1] * st.positions[tri[1]] + bary[2] * st.positions[tri[2]];
        QVERIFY((s.constraint(p).point - expect).norm() < 1e-12);
        QVERIFY((s.pointAt(0, s.constraint(p).s) - expect).norm() < 1e-9);
        QVERIFY(s.tissueForces().empty());  // slack: no tension, no force
    }
}

void TstSutureTissue::pullOnBothSidesDeformsVessel()
{
    const BuiltVessel v = buildVessel(smallVessel());
    MassSpringState st = restState(v.mesh);
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    s.setSurface(0, {&st.positions, &v.mesh.triangles, false});
    const auto tri = topTriangle(v, st.positions, -0.1);
    const double sp = s.swageArc(0) + 6.0;
    const int p = s.pierce(0, sp, {0, tri, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    const Vec3 hole0 = s.constraint(p).point;
    // Both forceps 2 mm up and 1 mm to either side, with 0.3 % too little thread between them.
    const Vec3 ha = hole0 + Vec3(-1.0, 0, 2.0), hb = hole0 + Vec3(1.0, 0, 2.0);
    const double arm = (ha - hole0).norm();
    s.grasp(0, sp - arm * 0.997, ha);
    s.grasp(0, sp + arm * 0.997, hb);
    s.step(1e-3);
    const double t0 = s.constraint(p).tensionBefore_uN;
    QVERIFY(std::abs(t0 - s.def().axialStiffness_uN * (1 / 0.997 - 1)) < 1e-6 * t0);
    QCOMPARE(int(s.tissueForces().size()), 3);
    // The pull is up (the two arms' horizontal parts cancel).
    Vec3 total = Vec3::Zero();
    for (const auto& f : s.tissueForces()) total += f.force_uN;
    QVERIFY(total.z() > 0 && std::abs(total.x()) < 1e-6 * total.z());
    double residual = 0;
    for (int k = 0; k < 4000; ++k) {
        residual = relax(v.mesh, st.positions, s.tissueForces(), 0, 2e-7);
        s.step(1e-3);
    }
    const Vec3 hole = s.constraint(p).point;
    const double t1 = s.constraint(p).tensionBefore_uN;
    qInfo("wall lifted %.4f mm, tension %.0f -> %.0f uN, residual force %.2f uN", hole.z() - hole0.z(), t0, t1, residual);
    QVERIFY(hole.z() - hole0.z() > 0.002);  // the wall is pulled up toward the forceps
    QVERIFY(t1 < t0);                       // and, giving way, relieves the stretch
    QVERIFY(t1 > 0);                        // but the thread is still taut
    // Near equilibrium: the vessel's spring forces carry the thread's pull.
    QVERIFY(residual < 0.05 * total.norm());
}

void TstSutureTissue::tighteningStitchDrawsVesselsTogether()
{
    VesselDef dl = smallVessel();
    VesselDef dr = dl;
    dr.origin = {2.6, 0.0, 0.0};  // right vessel from x = 2.6 back to its cut end at x = 0.6
    dr.axis = {-1.0, 0.0, 0.0};
    const BuiltVessel vl = buildVessel(dl), vr = buildVessel(dr);
    MassSpringState sl = restState(vl.mesh), sr = restState(vr.mesh);
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    s.setSurface(0, {&sl.positions, &vl.mesh.triangles, false});
    s.setSurface(1, {&sr.positions, &vr.mesh.triangles, false});
    const auto tl = topTriangle(vl, sl.positions, -0.1), tr = topTriangle(vr, sr.positions, 0.7);
    const Vec3 third{1.0 / 3, 1.0 / 3, 1.0 / 3};
    auto cut = [](const std::vector<Vec3>& x, const BuiltVessel& v, int ring) {
        double cx = 0, cy = 0, cz = 0;
        for (int k = 0; k < v.layout.nodesPerRing; ++k) {
            const Vec3& p = x[v.layout.node(0, ring, k)];
            cx += p.x(), cy += p.y(), cz += p.z();
        }
        const double n = v.layout.nodesPerRing;
        return Vec3(cx / n, cy / n, cz / n);
    };
    const double gap0 = (cut(sr.positions, vr, vr.layout.rings - 1) - cut(sl.positions, vl, vl.layout.rings - 1)).norm();
    // Forceps A - left wall - right wall - forceps B; both forceps straight above their walls.
    const double s0 = s.swageArc(0) + 4.0;
    const int a = s.grasp(0, s0, Vec3(-0.1, 0, 3.0));
    const int pl = s.pierce(0, s0 + 2.6, {0, tl, third});
    const int pr = s.pierce(0, s0 + 3.6, {1, tr, third});
    const int b = s.grasp(0, s0 + 6.2, Vec3(0.7, 0, 3.0));
    s.step(1e-3);
    QCOMPARE(s.constraint(a).tensionAfter_uN, 0.0);  // slack to begin with
    // The trainee pulls both ends up: 0.2 mm more path than thread.
    for (int k = 0; k < 30; ++k) {
        s.moveHard(a, Vec3(-0.1, 0, 3.0 + 0.01 * k));
        s.moveHard(b, Vec3(0.7, 0, 3.0 + 0.01 * k));
        s.step(1e-3);
    }
    double lastGap = gap0;
    for (int k = 0; k < 3000; ++k) {
        relax(vl.mesh, sl.positions, s.tissueForces(), 0, 2e-7);
        relax(vr.mesh, sr.positions, s.tissueForces(), 1, 2e-7);
        s.step(1e-3);
    }
    lastGap = (cut(sr.positions, vr, vr.layout.rings - 1) - cut(sl.positions, vl, vl.layout.rings - 1)).norm();
    const double span = (s.constraint(pr).point - s.constraint(pl).point).norm();
    qInfo("cut-end gap %.4f -> %.4f mm, tension %.0f uN, wall-to-wall %.4f mm", gap0, lastGap,
          s.constraint(pl).tensionAfter_uN, span);
    QVERIFY(s.constraint(pl).tensionAfter_uN > 0);
    QVERIFY(gap0 - lastGap > 0.005);  // drawn together
}

QTEST_GUILESS_MAIN(TstSutureTissue)
#include "tst_suture_tissue.moc"
