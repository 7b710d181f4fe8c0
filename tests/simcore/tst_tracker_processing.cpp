// Calibration, motion scaling, the One Euro filter and pivot calibration.
#include <simcore/definition_error.h>
#include <simcore/tracker/pivot_calibration.h>
#include <simcore/tracker/sample_processing.h>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace simcore;

class TstTrackerProcessing : public QObject {
    Q_OBJECT
private slots:
    void calibrationAndScaling();
    void tipOffsetFollowsOrientation();
    void badDefinitionsAreRefused();
    void oneEuroReducesJitterAtRest();
    void oneEuroFollowsFastMotion();
    void pivotRecoversTipOffset();
    void pivotWithoutRotationIsIllPosed();
};

void TstTrackerProcessing::calibrationAndScaling()
{
    SampleProcessingDef d;
    d.calibration = Eigen::Translation3d(10, 0, 0) * Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ());
    d.motionScale = 0.2;
    d.scaleCenter_mm = Vec3(10, 0, 0);
    SampleProcessor p(d);
    TrackerSample s;
    s.pose.position_mm = Vec3(5, 0, 0);  // rotated to (0, 5, 0), translated to (10, 5, 0), scaled about (10, 0, 0)
    const TrackerSample out = p.process(s);
    QVERIFY((out.pose.position_mm - Vec3(10, 1, 0)).norm() < 1e-12);
    // Orientation is rotated by the calibration too.
    QVERIFY(out.pose.orientation.angularDistance(Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()))) < 1e-12);
}

void TstTrackerProcessing::tipOffsetFollowsOrientation()
{
    SampleProcessingDef d;
    d.tipOffset_mm = Vec3(0, 0, 30);
    SampleProcessor p(d);
    TrackerSample s;
    s.pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));  // z -> -y
    const TrackerSample out = p.process(s);
    QVERIFY((out.pose.position_mm - Vec3(0, -30, 0)).norm() < 1e-12);
}

void TstTrackerProcessing::badDefinitionsAreRefused()
{
    SampleProcessingDef d;
    d.motionScale = 0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SampleProcessor{d});
    d = {};
    d.filter.enabled = true;
    d.filter.minCutoff_hz = -1;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
}

void TstTrackerProcessing::oneEuroReducesJitterAtRest()
{
    // A hand at rest with 0.05 mm tracker noise at 100 Hz: the filter must cut
    // the noise's standard deviation by at least a factor 3 (at 1 Hz cut-off
    // the first-order low-pass passes about sqrt(2*pi*1/100/2) ~ 0.18 of it).
    OneEuroDef f;
    f.enabled = true;
    f.minCutoff_hz = 1.0;
    f.beta = 0.01;
    OneEuroFilter filter(f);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    double rawVar = 0, outVar = 0;
    int n = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 raw(noise(rng), noise(rng), noise(rng));
        const Vec3 out = filter.filter(i * 0.01, raw);
        if (i < 200) continue;  // settle
        rawVar += raw.squaredNorm();
        outVar += out.squaredNorm();
        ++n;
    }
    QVERIFY(n > 0);
    QVERIFY2(std::sqrt(outVar / rawVar) < 1.0 / 3.0, qPrintable(QString::number(std::sqrt(outVar / rawVar))));
}

void TstTrackerProcessing::oneEuroFollowsFastMotion()
{
    // At 100 mm/s the speed-dependent cut-off must keep the lag below 1 mm,
    // where the rest cut-off alone (1 Hz: lag = v / (2 pi fc) ~ 16 mm) would not.
    OneEuroDef f;
    f.enabled = true;
    f.minCutoff_hz = 1.0;
    f.beta = 0.5;
    OneEuroFilter filter(f);
    Vec3 out;
    for (int i = 0; i <= 100; ++i) out = filter.filter(i * 0.01, Vec3(100.0 * i * 0.01, 0, 0));
    QVERIFY2(100.0 - out.x() < 1.0, qPrintable(QString::number(100.0 - out.x())));
    QVERIFY(100.0 - out.x() > 0.0);
}

void TstTrackerProcessing::pivotRecoversTipOffset()
{
    // A sensor 120 mm up a tool whose tip rests in a divot, pivoting by up to
    // 35 degrees in a cone, with 0.1 mm (1 sigma) position noise and 0.1 degree
    // orientation noise per reading, 600 readings.
    const Vec3 tip(1.5, -2.0, 120.0);
    const Vec3 pivot(40.0, 25.0, -10.0);
    std::mt19937 rng(11);
    std::normal_distribution<double> pn(0.0, 0.1), an(0.0, 0.1 * std::numbers::pi / 180.0);
    std::vector<Pose> poses;
    for (int i = 0; i < 600; ++i) {
        const double az = 2 * std::numbers::pi * i / 97.0, el = (35.0 * std::numbers::pi / 180.0) * (0.3 + 0.7 * std::fmod(i * 0.618, 1.0));
        const Quat R = Quat(Eigen::AngleAxisd(az, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(el, Vec3::UnitX())) *
                       Quat(Eigen::AngleAxisd(0.5 * az, Vec3::UnitZ()));
        Pose p;
        p.orientation = R;
        p.position_mm = pivot - R * tip;  // R*tip + p = pivot
        p.position_mm += Vec3(pn(rng), pn(rng), pn(rng));
        p.orientation = (p.orientation * Quat(Eigen::AngleAxisd(an(rng), Vec3(pn(rng), pn(rng), pn(rng)).normalized()))).normalized();
        poses.push_back(p);
    }
    const PivotCalibration c = calibratePivot(poses);
    QVERIFY(c.wellPosed);
    QVERIFY2((c.tipOffset_mm - tip).norm() < 0.1, qPrintable(QString::number((c.tipOffset_mm - tip).norm())));
    QVERIFY2((c.pivot_mm - pivot).norm() < 0.1, qPrintable(QString::number((c.pivot_mm - pivot).norm())));
    // The residual reflects the noise: ~0.1 mm * sqrt(3) + 120 mm * 0.1 deg, well under 1 mm.
    QVERIFY(c.rmsResidual_mm > 0.05 && c.rmsResidual_mm < 1.0);
}

void TstTrackerProcessing::pivotWithoutRotationIsIllPosed()
{
    std::vector<Pose> poses(50);
    for (std::size_t i = 0; i < poses.size(); ++i) poses[i].position_mm = Vec3(0, 0, 0.001 * double(i));
    QVERIFY(!calibratePivot(poses).wellPosed);
    QVERIFY(!calibratePivot({}).wellPosed);
}

QTEST_GUILESS_MAIN(TstTrackerProcessing)
#include "tst_tracker_processing.moc"
