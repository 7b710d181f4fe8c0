// Stitch segmentation from needle crossings on two real vessel meshes: passes,
// completion, back-wall catch, partial bites, bite and position in the material
// frame, spacing around the circumference. Expected values are computed here
// from the mesh's rest nodes by hand, not through StitchLog.
#include <simcore/metrics/stitch_log.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace simcore;

namespace {

struct Face {
    int triangle = -1;
    Vec3 centroid = Vec3::Zero();
};

// The triangle of the given tag whose centroid is nearest to axial distance
// `bite` from the cut and to `angleDeg` around +x from +z (towards -y).
Face faceNear(const MassSpringTemplate& m, SurfaceTag tag, double cutX, double axisSign, double bite, double angleDeg)
{
    const double a = angleDeg * std::numbers::pi / 180.0;
    Face best;
    double bestD = 1e300;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        if (m.triangleTags[t] != tag) continue;
        const auto& tri = m.triangles[t];
        const Vec3 c = (m.restPositions[tri[0]] + m.restPositions[tri[1]] + m.restPositions[tri[2]]) / 3.0;
        const double b = (cutX - c.x()) * axisSign;
        const double ang = std::atan2(-c.y(), c.z());
        const double d = std::abs(b - bite) + 0.5 * std::abs(std::remainder(ang - a, 2 * std::numbers::pi));
        if (d < bestD) {
            bestD = d;
            best = {int(t), c};
        }
    }
    return best;
}

SimEvent crossing(double t, bool entry, const std::string& vessel, const std::string& face, const Face& f, double angleError)
{
    return SimEvent{t, entry ? "needle_entry" : "needle_exit", {}}
        .with("object", vessel)
        .with("face", face)
        .with("triangle", double(f.triangle))
        .with("barycentric", Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3))
        .with("point_mm", f.centroid)
        .with("angle_error_deg", angleError);
}

double angleOfCentroid(const Vec3& c) { return std::atan2(-c.y(), c.z()) * 180.0 / std::numbers::pi; }

const MetricValue& metric(const std::vector<MetricValue>& all, const std::string& key)
{
    for (const auto& m : all)
        if (m.name == key) return m;
    qFatal("no metric %s", key.c_str());
    return all.front();
}

std::vector<double> numbers(const std::vector<MetricValue>& all, const std::string& key)
{
    return std::get<std::vector<double>>(metric(all, key).value);
}

}  // namespace

class TstStitchLog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void completeStitchMeasuresBothBites();
    void backWallCatchIsFlagged();
    void partialBiteIsNoPass();
    void evenStitchesHaveEvenSpacing();
    void rimNodeIsOnTheOuterCutEdge();

private:
    StitchLog freshLog() const;
    // One complete stitch at `angle`, 0.3 mm bites, its four crossings 0.1 s apart after t.
    void observeStitch(StitchLog& log, double& t, double angle, std::vector<SimEvent>& derived) const;
    BuiltVessel a_, b_;
    VesselDef defA_, defB_;
};

void TstStitchLog::initTestCase()
{
    defA_ = defaultVesselDef();
    defA_.origin = Vec3(-6.1, 0, 0);
    defA_.axis = Vec3(1, 0, 0);
    defA_.rings = 40;
    defA_.nodesPerRing = 24;
    defB_ = defA_;
    defB_.origin = Vec3(6.1, 0, 0);
    defB_.axis = Vec3(-1, 0, 0);
    a_ = buildVessel(defA_);
    b_ = buildVessel(defB_);
}

StitchLog TstStitchLog::freshLog() const
{
    return StitchLog({{"vessel_a", &a_.mesh, Vec3(-0.1, 0, 0), Vec3(1, 0, 0), 0.5, 0.125},
                      {"vessel_b", &b_.mesh, Vec3(0.1, 0, 0), Vec3(-1, 0, 0), 0.5, 0.125}});
}

void TstStitchLog::observeStitch(StitchLog& log, double& t, double angle, std::vector<SimEvent>& derived) const
{
    log.observe(crossing(t += 1, true, "vessel_a", "outer", faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, angle), 1), derived);
    log.observe(crossing(t += 0.1, false, "vessel_a", "lumen", faceNear(a_.mesh, SurfaceTag::Lumen, -0.1, 1, 0.3, angle), 1), derived);
    log.observe(crossing(t += 0.1, true, "vessel_b", "lumen", faceNear(b_.mesh, SurfaceTag::Lumen, 0.1, -1, 0.3, angle), 1), derived);
    log.observe(crossing(t += 0.1, false, "vessel_b", "outer", faceNear(b_.mesh, SurfaceTag::Outer, 0.1, -1, 0.3, angle), 1), derived);
}

void TstStitchLog::completeStitchMeasuresBothBites()
{
    StitchLog log = freshLog();
    const Face aOut = faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, 20);
    const Face aIn = faceNear(a_.mesh, SurfaceTag::Lumen, -0.1, 1, 0.25, 20);
    const Face bIn = faceNear(b_.mesh, SurfaceTag::Lumen, 0.1, -1, 0.25, 22);
    const Face bOut = faceNear(b_.mesh, SurfaceTag::Outer, 0.1, -1, 0.4, 22);
    std::vector<SimEvent> derived;
    log.observe(crossing(1.0, true, "vessel_a", "outer", aOut, 3.0), derived);
    log.observe(crossing(1.1, false, "vessel_a", "lumen", aIn, 5.0), derived);
    QCOMPARE(derived.size(), std::size_t(1));
    QCOMPARE(derived[0].type, std::string("full_thickness_pass"));
    QCOMPARE(derived[0].text("direction"), std::string("inward"));
    QCOMPARE(log.completeCount(), 0);
    log.observe(crossing(1.5, true, "vessel_b", "lumen", bIn, 4.0), derived);
    log.observe(crossing(1.7, false, "vessel_b", "outer", bOut, 7.0), derived);
    QCOMPARE(derived.size(), std::size_t(3));
    QCOMPARE(derived[2].type, std::string("stitch_complete"));
    QCOMPARE(log.completeCount(), 1);
    QCOMPARE(log.backWallCatches(), 0);

    const auto m = log.values(3.0);
    QCOMPARE(std::get<std::int64_t>(metric(m, "stitches").value), std::int64_t(1));
    // First bite: where the needle went into A; second: where it went into B (its lumen face).
    const double biteA = -0.1 - aOut.centroid.x(), biteB = bIn.centroid.x() - 0.1;
    QVERIFY(std::abs(numbers(m, "bite_mm")[0] - biteA) < 1e-12);
    QVERIFY(std::abs(numbers(m, "bite_second_mm")[0] - biteB) < 1e-12);
    QVERIFY(std::abs(biteA - 0.3) < 0.1);  // the face picked is the one asked for
    QVERIFY(std::abs(numbers(m, "bite_symmetry_mm")[0] - std::abs(biteA - biteB)) < 1e-12);
    QVERIFY(std::abs(numbers(m, "stitch_position_deg")[0] - angleOfCentroid(aOut.centroid)) < 1e-9);
    QCOMPARE(numbers(m, "entry_angle_error_deg")[0], 3.0);
    QCOMPARE(numbers(m, "exit_angle_error_deg")[0], 7.0);
    QCOMPARE(numbers(m, "time_per_stitch_s")[0], 2.0);
    QCOMPARE(std::get<std::vector<std::string>>(metric(m, "knots").value), std::vector<std::string>{"none"});
}

void TstStitchLog::backWallCatchIsFlagged()
{
    StitchLog log = freshLog();
    std::vector<SimEvent> derived;
    // Through the front wall at the top, then on through the back wall at the bottom.
    log.observe(crossing(1.0, true, "vessel_a", "outer", faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, 0), 2.0), derived);
    log.observe(crossing(1.1, false, "vessel_a", "lumen", faceNear(a_.mesh, SurfaceTag::Lumen, -0.1, 1, 0.3, 0), 2.0), derived);
    log.observe(crossing(1.3, true, "vessel_a", "lumen", faceNear(a_.mesh, SurfaceTag::Lumen, -0.1, 1, 0.3, 180), 2.0), derived);
    log.observe(crossing(1.4, false, "vessel_a", "outer", faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, 180), 2.0), derived);
    QCOMPARE(log.backWallCatches(), 1);
    QCOMPARE(log.completeCount(), 0);
    QCOMPARE(derived.back().type, std::string("back_wall_catch"));
    QCOMPARE(derived.back().text("object"), std::string("vessel_a"));
    // Carrying on into B completes the stitch, still marked.
    log.observe(crossing(1.6, true, "vessel_b", "lumen", faceNear(b_.mesh, SurfaceTag::Lumen, 0.1, -1, 0.3, 0), 2.0), derived);
    log.observe(crossing(1.7, false, "vessel_b", "outer", faceNear(b_.mesh, SurfaceTag::Outer, 0.1, -1, 0.3, 0), 2.0), derived);
    QCOMPARE(log.completeCount(), 1);
    QVERIFY(log.stitches().front().backWallCatch);
    QCOMPARE(std::get<std::int64_t>(metric(log.values(2), "back_wall_catches").value), std::int64_t(1));
}

void TstStitchLog::partialBiteIsNoPass()
{
    StitchLog log = freshLog();
    std::vector<SimEvent> derived;
    const Face f = faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, 0);
    log.observe(crossing(1.0, true, "vessel_a", "outer", f, 2.0), derived);
    log.observe(crossing(1.1, false, "vessel_a", "outer", faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.5, 0), 2.0), derived);
    // A cut-end crossing is no wall either.
    log.observe(crossing(1.2, true, "vessel_a", "cut_end", f, 2.0), derived);
    log.observe(crossing(1.3, false, "vessel_a", "lumen", f, 2.0), derived);
    QVERIFY(derived.empty());
    QCOMPARE(log.completeCount(), 0);
    QCOMPARE(std::get<std::int64_t>(metric(log.values(2), "stitches").value), std::int64_t(0));
}

void TstStitchLog::evenStitchesHaveEvenSpacing()
{
    StitchLog log = freshLog();
    std::vector<SimEvent> derived;
    std::vector<double> positions;
    double t = 0;
    for (double angle : {60.0, -60.0, 0.0}) {
        positions.push_back(angleOfCentroid(faceNear(a_.mesh, SurfaceTag::Outer, -0.1, 1, 0.3, angle).centroid));
        observeStitch(log, t, angle, derived);
    }
    const auto m = log.values(t + 1);
    QCOMPARE(std::get<std::int64_t>(metric(m, "stitches").value), std::int64_t(3));
    std::sort(positions.begin(), positions.end());
    const auto spacing = numbers(m, "stitch_spacing_mm");
    // Three stitches over a third of the circle: two spacings, the closing 240 deg is no spacing.
    QCOMPARE(spacing.size(), std::size_t(2));
    for (int k = 0; k < 2; ++k)
        QVERIFY(std::abs(spacing[k] - (positions[k + 1] - positions[k]) * std::numbers::pi / 180.0 * 0.5) < 1e-9);
    // The mesh's faces sit within half a face (7.5 deg) of the angle asked for.
    QVERIFY(std::abs(spacing[0] - std::numbers::pi / 3 * 0.5) < 0.07);
    QVERIFY(std::get<double>(metric(m, "spacing_unevenness").value) < 0.15);
}

// The node where a stitch's end gap is measured: on the cut end's ring, in the
// outer layer, at the stitch's position round the circumference (nearest of
// the 24 nodes of a ring, so within half their 15 degree spacing), on either
// vessel; and the gap set for a stitch comes out as end_gap_mm.
void TstStitchLog::rimNodeIsOnTheOuterCutEdge()
{
    const StitchLog log = freshLog();
    double outerA = 0.0;
    for (const Vec3& p : a_.mesh.restPositions) outerA = std::max(outerA, std::hypot(p.y(), p.z()));
    for (const double deg : {0.0, 20.0, 90.0, 179.0, -135.0}) {
        const double along = deg * std::numbers::pi / 180.0 * 0.5;
        for (int v = 0; v < 2; ++v) {
            const int n = log.rimNode(v, along);
            QVERIFY(n >= 0);
            const Vec3 p = (v == 0 ? a_ : b_).mesh.restPositions[n];
            QVERIFY2(std::abs(p.x() - (v == 0 ? -0.1 : 0.1)) < 1e-9, qPrintable(QString("vessel %1 node x %2").arg(v).arg(p.x())));
            QVERIFY(std::abs(std::hypot(p.y(), p.z()) - outerA) < 1e-9);
            const double off = std::abs(std::remainder(angleOfCentroid(p) - deg, 360.0));
            QVERIFY2(off <= 7.5 + 1e-9, qPrintable(QString("vessel %1 at %2 deg: node at %3 deg").arg(v).arg(deg).arg(angleOfCentroid(p))));
        }
    }
    // A complete stitch with a gap set reports it.
    StitchLog done = freshLog();
    std::vector<SimEvent> derived;
    double t = 0;
    observeStitch(done, t, 20, derived);
    done.setEndGap(0, 0.042);
    QCOMPARE(numbers(done.values(2.0), "end_gap_mm"), std::vector<double>{0.042});
}

QTEST_GUILESS_MAIN(TstStitchLog)
#include "tst_stitch_log.moc"
