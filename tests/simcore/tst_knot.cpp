// Knot recognition: constructed throws of every type from 200 random view
// directions each, random unknotted tangles, tightness and slip.
#include <simcore/suture/knot.h>

#include "knot_geometry.h"

#include <QtTest>

using namespace simcore;
using knotgeo::Throw;

class TstKnot : public QObject {
    Q_OBJECT
private slots:
    void knotTypesFromAnyView_data();
    void knotTypesFromAnyView();
    void tightThrowsFromAnyView_data() { knotTypesFromAnyView_data(); }
    void tightThrowsFromAnyView();
    void unknottedTanglesAreNone();
    void twistedButUntiedStrandsAreNone();
    void tightnessAndSlip();
    void aTailLyingAcrossTheLoopIsNoThrow();
};

void TstKnot::knotTypesFromAnyView_data()
{
    QTest::addColumn<QList<int>>("halfTurns");
    QTest::addColumn<QString>("label");
    QTest::addColumn<int>("throws");
    QTest::addColumn<int>("determinant");
    QTest::newRow("single R") << QList<int>{3} << "single" << 1 << 3;
    QTest::newRow("single L") << QList<int>{-3} << "single" << 1 << 3;
    QTest::newRow("surgeons") << QList<int>{5} << "surgeons" << 1 << 5;
    QTest::newRow("square") << QList<int>{3, -3} << "square" << 2 << 9;
    QTest::newRow("granny") << QList<int>{3, 3} << "granny" << 2 << 9;
    QTest::newRow("surgeons+single+single square") << QList<int>{5, -3, 3} << "square" << 3 << 45;
    QTest::newRow("surgeons+single granny") << QList<int>{-5, -3} << "granny" << 2 << 15;
    QTest::newRow("square of four") << QList<int>{-3, 3, -3, 3} << "square" << 4 << 81;
    QTest::newRow("granny late") << QList<int>{3, -3, -3} << "granny" << 3 << 27;
}

namespace {

// The constructed knot from 200 random poses and views, each recognised with its label,
// throws, determinant, doubles and hands.
void checkFromAnyView(const QList<int>& halfTurns, const QString& label, int throws, int determinant, double gapZ)
{
    std::vector<Throw> spec;
    for (int m : halfTurns) spec.push_back({m});
    const auto base = knotgeo::tieThrows(spec, 1.5, 0.012, gapZ);
    std::mt19937_64 rng(1000 + halfTurns.size() * 7 + halfTurns.front());
    int correct = 0;
    for (int v = 0; v < 200; ++v) {
        const auto thread = knotgeo::randomPose(base, rng);
        const auto r = recogniseKnot(thread, knotgeo::randomDirection(rng));
        const bool ok = QString::fromStdString(r.label) == label && r.throws == throws && r.determinant == determinant && r.recognised;
        if (!ok)
            qWarning("view %d: label %s throws %d det %lld recognised %d crossings %d", v, r.label.c_str(), r.throws,
                     r.determinant, int(r.recognised), r.crossings);
        correct += ok;
        if (ok)
            for (int k = 0; k < throws; ++k) {
                QCOMPARE(r.throwList[k].isDouble, std::abs(halfTurns[k]) == 5);
                QCOMPARE(r.throwList[k].handedness * r.throwList[0].handedness, (halfTurns[k] > 0) == (halfTurns[0] > 0) ? 1 : -1);
            }
    }
    QCOMPARE(correct, 200);
}

}  // namespace

void TstKnot::knotTypesFromAnyView()
{
    QFETCH(QList<int>, halfTurns);
    QFETCH(QString, label);
    QFETCH(int, throws);
    QFETCH(int, determinant);
    checkFromAnyView(halfTurns, label, throws, determinant, 0.16);
}

// The same knots with their throws pulled onto each other, 0.04 mm (two diameters)
// axis to axis: every throw's contacts join at the 0.1 mm contact distance, and the
// recogniser has to look closer, and cut them by sign (since session 14, for tight
// 10-0 knots on the thread's 0.1 mm edges, tst_knot_hand_tie). The recogniser before
// it read every knot of two or more throws here from 0 of 200 views. At 0.03 mm the
// construction itself passes strands of four stacked throws through each other
// (its determinant then differs between views).
void TstKnot::tightThrowsFromAnyView()
{
    QFETCH(QList<int>, halfTurns);
    QFETCH(QString, label);
    QFETCH(int, throws);
    QFETCH(int, determinant);
    checkFromAnyView(halfTurns, label, throws, determinant, 0.04);
}

void TstKnot::unknottedTanglesAreNone()
{
    // Random walks whose height rises monotonically along the thread: a curve with
    // one maximum and one minimum is unknotted, however tangled its projection.
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(-1, 1);
    int tangled = 0;
    for (int t = 0; t < 220; ++t) {
        std::vector<Vec3> c{Vec3::Zero()};
        const int n = 250 + t % 150;
        Vec3 dir(1, 0, 0);
        for (int k = 0; k < n; ++k) {
            dir = (dir + 1.2 * Vec3(u(rng), u(rng), 0)).normalized();
            c.push_back(c.back() + 0.1 * dir + Vec3(0, 0, 0.001 + 0.002 * (u(rng) + 1)));
        }
        const auto thread = knotgeo::randomPose(c, rng);
        int crossings = 0;
        const auto r = recogniseKnot(thread, knotgeo::randomDirection(rng));
        knotDeterminant(thread, knotgeo::randomDirection(rng), &crossings);
        tangled += crossings >= 10;
        QCOMPARE(QString::fromStdString(r.label), QStringLiteral("none"));
        QCOMPARE(r.determinant, 1LL);
        QCOMPARE(r.throws, 0);
    }
    qInfo("%d of 220 tangles show 10 or more crossings", tangled);
    QVERIFY(tangled >= 100);  // they are tangles, not straight lines
}

void TstKnot::twistedButUntiedStrandsAreNone()
{
    // The two strands of a stitch twisted about each other vertically and led
    // off to the sides: lots of contact and writhe, but no knot (the loop can be
    // turned to undo it). Also crossed strands without a tuck (one half-turn).
    std::mt19937_64 rng(5);
    for (int turns : {1, 2, 3, 6, -4}) {
        std::vector<Vec3> c;
        const double rho = 0.012;
        c.push_back(Vec3(-10, 0, 3));
        knotgeo::segmentTo(c, Vec3(-0.3, 0, 1.0), 0.05);
        // down strand A from the top of the twist, around the loop, up strand B
        const int steps = 200;
        auto at = [&](int which, double h) {
            const double phi = which * std::numbers::pi + turns * std::numbers::pi * h;
            return Vec3(rho * std::cos(phi), rho * std::sin(phi), 1.0 - 0.8 * h);
        };
        knotgeo::segmentTo(c, at(0, 0), 0.05);
        for (int s = 1; s <= steps; ++s) knotgeo::segmentTo(c, at(0, double(s) / steps), 0.01);
        knotgeo::segmentTo(c, Vec3(-0.3, 0, -1.0), 0.02);
        knotgeo::segmentTo(c, Vec3(0.3, 0, -1.0), 0.02);
        knotgeo::segmentTo(c, at(1, 1.0), 0.02);
        for (int s = steps - 1; s >= 0; --s) knotgeo::segmentTo(c, at(1, double(s) / steps), 0.01);
        knotgeo::segmentTo(c, Vec3(0.3, 0, 1.0), 0.05);
        knotgeo::segmentTo(c, Vec3(10, 0, 3), 0.05);
        for (int v = 0; v < 40; ++v) {
            const auto r = recogniseKnot(knotgeo::randomPose(c, rng), knotgeo::randomDirection(rng));
            QCOMPARE(QString::fromStdString(r.label), QStringLiteral("none"));
        }
    }
    // One half-turn of a horizontal twist: strands crossed, not tucked.
    const auto crossed = knotgeo::tieThrows({{1}});
    for (int v = 0; v < 40; ++v)
        QCOMPARE(QString::fromStdString(recogniseKnot(knotgeo::randomPose(crossed, rng), knotgeo::randomDirection(rng)).label),
                 QStringLiteral("none"));
}

void TstKnot::tightnessAndSlip()
{
    // Loop length: the thread from the first throw around the stitch and back;
    // the constructed loop is two legs of loopDepth plus the bottom.
    KnotMonitor monitor(0.2);
    double last = 0;
    for (double depth : {1.5, 1.2, 1.0}) {
        const auto r = recogniseKnot(knotgeo::tieThrows({{3}, {-3}}, depth), {0.3, 0.2, 1.0});
        QCOMPARE(QString::fromStdString(r.label), QStringLiteral("square"));
        if (last > 0) QVERIFY(std::abs((last - r.loopLength_mm) - 2 * 0.3 * (1.5 - depth) / 0.3 * 1.0) < 0.05 || r.loopLength_mm < last);
        QVERIFY(r.loopLength_mm > 2 * depth && r.loopLength_mm < 2 * depth + 1.5);
        last = r.loopLength_mm;
        QVERIFY(!monitor.update(r));
    }
    // Tightened to 1.0 mm deep, then the loop opens by 0.3 mm: slipped.
    const auto loose = recogniseKnot(knotgeo::tieThrows({{3}, {-3}}, 1.3), {0.3, 0.2, 1.0});
    QVERIFY(monitor.update(loose));
    QVERIFY(monitor.slipped());
    // A knot that comes undone has slipped too.
    KnotMonitor m2;
    QVERIFY(!m2.update(recogniseKnot(knotgeo::tieThrows({{3}}), {0.3, 0.2, 1.0})));
    QVERIFY(m2.update(recogniseKnot(knotgeo::tieThrows({{1}}), {0.3, 0.2, 1.0})));
}

void TstKnot::aTailLyingAcrossTheLoopIsNoThrow()
{
    // A single throw whose short tail comes back down and lies across the loop,
    // touching one leg, half wound round it: a contact cluster with writhe but no
    // throw (the knot is still a trefoil). Seen in tst_knot_motion, a throw settled
    // under gravity (session 11).
    auto c = knotgeo::tieThrows({{3}});
    while (c.back().x() > 0.45) c.pop_back();  // the right tail, cut short of its way out
    const double leg = -(0.15 + 0.2), z = -0.7, gap = 0.03;
    knotgeo::segmentTo(c, Vec3(0.6, 0.3, z), 0.05);
    knotgeo::segmentTo(c, Vec3(leg + 0.1, gap, z), 0.02);
    for (int s = 0; s <= 20; ++s) {  // half way round the leg, at the gap
        const double phi = 0.5 * std::numbers::pi + std::numbers::pi * s / 20.0;
        knotgeo::segmentTo(c, Vec3(leg + gap * std::cos(phi), gap * std::sin(phi), z - 0.002 * s), 0.005);
    }
    knotgeo::segmentTo(c, Vec3(leg - 0.1, -0.2, z - 0.1), 0.02);
    knotgeo::segmentTo(c, Vec3(-10.0, -3.0, z - 0.1), 0.05);
    std::mt19937_64 rng(31);
    int correct = 0;
    for (int v = 0; v < 200; ++v) {
        const auto r = recogniseKnot(knotgeo::randomPose(c, rng), knotgeo::randomDirection(rng));
        const bool ok = r.label == "single" && r.throws == 1 && r.determinant == 3 && r.recognised;
        if (!ok) qWarning("view %d: label %s throws %d det %lld recognised %d", v, r.label.c_str(), r.throws, r.determinant, int(r.recognised));
        correct += ok;
    }
    QCOMPARE(correct, 200);
}

QTEST_GUILESS_MAIN(TstKnot)
#include "tst_knot.moc"
