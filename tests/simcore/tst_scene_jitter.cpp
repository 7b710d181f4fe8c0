// run --jitter: each vessel end moved within 0.2 mm and turned within 5 deg,
// reproducibly, about its cut end.
#include <simcore/scene_jitter.h>

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace simcore;

namespace {

SceneDef twoEnds()
{
    SceneDef s;
    s.name = "two-ends";
    VesselObjectDef a{"vessel_a", defaultVesselDef()};
    a.vessel.origin = Vec3(-6.1, 0, 0);
    a.vessel.axis = Vec3(1, 0, 0);
    VesselObjectDef b{"vessel_b", a.vessel};
    b.vessel.origin = Vec3(6.1, 0, 0);
    b.vessel.axis = Vec3(-1, 0, 0);
    s.vessels = {a, b};
    return s;
}

Vec3 cutOf(const VesselDef& d) { return d.origin + d.axis.normalized() * d.length_mm; }

}  // namespace

class TstSceneJitter : public QObject {
    Q_OBJECT
private slots:
    void sameSeedSamePlacement();
    void withinBoundsAndUsesThem();
};

void TstSceneJitter::sameSeedSamePlacement()
{
    SceneDef s1 = twoEnds(), s2 = twoEnds(), s3 = twoEnds();
    jitterScene(s1, 42);
    jitterScene(s2, 42);
    jitterScene(s3, 43);
    for (int v = 0; v < 2; ++v) {
        QCOMPARE(s1.vessels[v].vessel.origin, s2.vessels[v].vessel.origin);
        QCOMPARE(s1.vessels[v].vessel.axis, s2.vessels[v].vessel.axis);
    }
    QVERIFY((s1.vessels[0].vessel.origin - s3.vessels[0].vessel.origin).norm() > 1e-6);
    // The two ends of one scene move independently.
    const Vec3 d0 = cutOf(s1.vessels[0].vessel) - Vec3(-0.1, 0, 0), d1 = cutOf(s1.vessels[1].vessel) - Vec3(0.1, 0, 0);
    QVERIFY((d0 - d1).norm() > 1e-6);
}

void TstSceneJitter::withinBoundsAndUsesThem()
{
    double maxShift = 0, maxTurn = 0;
    for (std::uint64_t seed = 0; seed < 1000; ++seed) {
        SceneDef s = twoEnds();
        const SceneDef nominal = s;
        const auto j = jitterScene(s, seed);
        QCOMPARE(j.size(), std::size_t(2));
        for (int v = 0; v < 2; ++v) {
            const VesselDef& n = nominal.vessels[v].vessel;
            const VesselDef& d = s.vessels[v].vessel;
            const double shift = (cutOf(d) - cutOf(n)).norm();
            const double turn = std::acos(std::clamp(d.axis.normalized().dot(n.axis.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
            QVERIFY2(shift <= 0.2 + 1e-12, qPrintable(QString::number(shift)));
            // Never more than 0.05 mm out of the cut, into the gap.
            QVERIFY((cutOf(d) - cutOf(n)).dot(n.axis.normalized()) <= 0.05 + 1e-12);
            QVERIFY2(turn <= 5.0 + 1e-9, qPrintable(QString::number(turn)));
            QVERIFY(std::abs(shift - j[v].shift_mm.norm()) < 1e-12);
            QVERIFY(std::abs(turn - j[v].turn_deg) < 1e-6);
            QVERIFY(std::abs(d.length_mm - n.length_mm) < 1e-15);
            maxShift = std::max(maxShift, shift);
            maxTurn = std::max(maxTurn, turn);
        }
    }
    // 2000 draws cover the range: the bounds are reached, not just respected.
    QVERIFY(maxShift > 0.19);
    QVERIFY(maxTurn > 4.95);
}

QTEST_GUILESS_MAIN(TstSceneJitter)
#include "tst_scene_jitter.moc"
