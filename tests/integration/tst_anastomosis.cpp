// The anastomosis exercise through `microsim-cli run`, as a supervisor's
// scripts use it: the expert's stitches and the novices' one error each, every
// stitch metric checked against values computed here from the events and the
// scene file, independently of StitchLog.
#include "cli_runner.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace {

using V3 = std::array<double, 3>;

V3 vec(const QJsonValue& v)
{
    if (v.isArray()) {
        const QJsonArray a = v.toArray();
        return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
    }
    const QJsonObject o = v.toObject();
    return {o.value("x").toDouble(), o.value("y").toDouble(), o.value("z").toDouble()};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scaled(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 unit(const V3& a) { return scaled(a, 1.0 / std::sqrt(dot(a, a))); }

struct End {
    V3 cut, axis;
};

// The vessel ends as the scene file places them, or as the run's jitter moved them.
QHash<QString, End> endsOf(const QJsonObject& run, const QString& sceneFile)
{
    QHash<QString, End> ends;
    QFile f(sceneFile);
    if (!f.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(sceneFile));
    for (const QJsonValue& v : QJsonDocument::fromJson(f.readAll()).object().value("objects").toArray()) {
        const QJsonObject o = v.toObject();
        if (o.value("type").toString() != "vessel") continue;
        const V3 axis = unit(vec(o.value("axis")));
        ends.insert(o.value("name").toString(), {add(vec(o.value("origin_mm")), scaled(axis, o.value("length_mm").toDouble())), axis});
    }
    for (const QJsonValue& v : run.value("jitter").toObject().value("vessels").toArray()) {
        const QJsonObject o = v.toObject();
        ends[o.value("object").toString()] = {vec(o.value("cut_end_mm")), vec(o.value("axis"))};
    }
    return ends;
}

double angleError(const QJsonObject& e)
{
    const double c = std::min(1.0, std::abs(dot(unit(vec(e.value("direction"))), unit(vec(e.value("normal"))))));
    return std::acos(c) * 180.0 / std::numbers::pi;
}

// A stitch, found from the raw crossings: into the first vessel's outer face,
// out of the second vessel's outer face.
struct Found {
    double bite = 0, secondBite = 0, entryError = 0, exitError = 0;
};

std::vector<Found> stitchesFromEvents(const QJsonObject& run, const QHash<QString, End>& ends, int* backWalls)
{
    std::vector<Found> out;
    *backWalls = 0;
    QString firstVessel;
    Found cur;
    bool open = false, intoLumenOfFirst = false;
    for (const QJsonValue& v : run.value("events").toArray()) {
        const QJsonObject e = v.toObject();
        const QString type = e.value("type").toString(), vessel = e.value("object").toString(), face = e.value("face").toString();
        if (!ends.contains(vessel)) continue;
        const End& end = ends[vessel];
        const V3 p = vec(e.value("point_mm"));
        if (type == "needle_entry" && face == "outer" && !open) {
            open = true;
            intoLumenOfFirst = false;
            firstVessel = vessel;
            cur = Found{};
            cur.bite = dot(sub(end.cut, p), end.axis);
            cur.entryError = angleError(e);
        } else if (open && type == "needle_exit" && face == "lumen" && vessel == firstVessel) {
            intoLumenOfFirst = true;
        } else if (open && type == "needle_exit" && face == "outer" && vessel == firstVessel && intoLumenOfFirst) {
            ++*backWalls;  // out through the first vessel's other wall
            intoLumenOfFirst = false;
        } else if (open && type == "needle_entry" && face == "lumen" && vessel != firstVessel) {
            cur.secondBite = dot(sub(end.cut, p), end.axis);
        } else if (open && type == "needle_exit" && face == "outer" && vessel != firstVessel) {
            cur.exitError = angleError(e);
            out.push_back(cur);
            open = false;
        }
    }
    return out;
}

std::vector<double> numbers(const QJsonObject& metrics, const char* key)
{
    std::vector<double> v;
    for (const QJsonValue& x : metrics.value(key).toArray()) v.push_back(x.toDouble());
    return v;
}

const QString kScene = QStringLiteral(MICROSIM_SOURCE_DIR "/curriculum/scenes/end-to-end-1mm.json");

QJsonObject runPilot(const QString& pilot, const QStringList& extra = {})
{
    const CliResult r = runProgram(QStringLiteral("microsim-cli"),
                                   QStringList{"run", "--scene", "end-to-end-1mm", "--autopilot", pilot, "--json"} + extra, {},
                                   QProcessEnvironment::systemEnvironment(), 1200000);
    if (r.exitCode != 0) qWarning() << pilot << "exit" << r.exitCode << r.err.left(2000);
    return parseJson(r);
}

// A shipped autopilot cut to its first stitch (written into dir): a novice's one error
// shows in one stitch, and three would triple the run time.
QString firstStitchOnly(const QString& pilot, const QTemporaryDir& dir)
{
    QFile in(QStringLiteral(MICROSIM_SOURCE_DIR "/curriculum/autopilot/") + pilot + QStringLiteral(".json"));
    if (!in.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(in.fileName()));
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    o.insert("stitches", QJsonArray{o.value("stitches").toArray().first()});
    const QString path = dir.filePath(pilot + QStringLiteral(".json"));
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    out.write(QJsonDocument(o).toJson());
    return path;
}

int eventCount(const QJsonObject& run, const char* type)
{
    int n = 0;
    for (const QJsonValue& v : run.value("events").toArray()) n += v.toObject().value("type").toString() == QLatin1String(type) ? 1 : 0;
    return n;
}

// Never-events every attempt is checked for besides its stitch metrics; none of the
// novices' errors is a tear, so no attempt may tear a vessel (counted from the
// events too, not only from the metric).
void checkNoOtherNeverEvent(const QJsonObject& run)
{
    const QJsonObject m = run.value("metrics").toObject();
    qInfo("tissue: max strain %.4f, %d over-strain events", m.value("max_tissue_strain").toDouble(), m.value("tissue_over_strain_events").toInt());
    QCOMPARE(m.value("needle_drops").toInt(), 0);
    QCOMPARE(m.value("instrument_collisions").toInt(), 0);
    QCOMPARE(m.value("tissue_tears").toInt(), 0);
    QCOMPARE(eventCount(run, "tissue_tear"), 0);
}

// Checks the run's stitch metrics against the stitches found from its events.
void checkAgainstEvents(const QJsonObject& run)
{
    const QJsonObject m = run.value("metrics").toObject();
    int backWalls = 0;
    const std::vector<Found> found = stitchesFromEvents(run, endsOf(run, kScene), &backWalls);
    QCOMPARE(m.value("stitches").toInt(), int(found.size()));
    QCOMPARE(m.value("back_wall_catches").toInt(), backWalls);
    const auto bite = numbers(m, "bite_mm"), bite2 = numbers(m, "bite_second_mm");
    const auto entry = numbers(m, "entry_angle_error_deg"), exit = numbers(m, "exit_angle_error_deg");
    QCOMPARE(bite.size(), found.size());
    QCOMPARE(bite2.size(), found.size());
    for (std::size_t k = 0; k < found.size(); ++k) {
        QVERIFY2(std::abs(bite[k] - found[k].bite) < 0.01, qPrintable(QString("stitch %1: bite %2, from events %3").arg(k).arg(bite[k]).arg(found[k].bite)));
        QVERIFY2(std::abs(bite2[k] - found[k].secondBite) < 0.01, qPrintable(QString("stitch %1: second bite %2, from events %3").arg(k).arg(bite2[k]).arg(found[k].secondBite)));
        QVERIFY2(std::abs(entry[k] - found[k].entryError) < 1.0, qPrintable(QString("stitch %1: entry %2, from events %3").arg(k).arg(entry[k]).arg(found[k].entryError)));
        QVERIFY2(std::abs(exit[k] - found[k].exitError) < 1.0, qPrintable(QString("stitch %1: exit %2, from events %3").arg(k).arg(exit[k]).arg(found[k].exitError)));
    }
}

}  // namespace

class TstAnastomosis : public QObject {
    Q_OBJECT
private slots:
    void expertStitchesPerpendicularAtTheBite_data();
    void expertStitchesPerpendicularAtTheBite();
    void eachNoviceIsFlaggedByItsMetric_data();
    void eachNoviceIsFlaggedByItsMetric();
};

void TstAnastomosis::expertStitchesPerpendicularAtTheBite_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::newRow("nominal") << QStringList{};
    // CI runs two jittered placements; MICROSIM_LONG_TESTS=1 runs the ten.
    const int seeds = qEnvironmentVariableIsSet("MICROSIM_LONG_TESTS") ? 10 : 2;
    for (int s = 1; s <= seeds; ++s) QTest::newRow(qPrintable(QString("jitter %1").arg(s))) << QStringList{"--jitter", QString::number(s)};
}

// The gap between the two cut ends where each stitch joins them, from the dumped
// final state: on each vessel the node nearest the outer rim of its cut end at
// the stitch's position round the circumference (angle from +z projected on
// the first vessel's cross-section, as the metrics measure it).
std::vector<double> endGapsFromDump(const QJsonObject& run, const QString& dumpFile, const std::vector<double>& positionsDeg)
{
    QFile f(dumpFile);
    if (!f.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(dumpFile));
    const QJsonObject objects = QJsonDocument::fromJson(f.readAll()).object().value("objects").toObject();
    const QHash<QString, End> ends = endsOf(run, kScene);
    const End a = ends.value("vessel_a"), b = ends.value("vessel_b");
    V3 up = sub({0, 0, 1}, scaled(a.axis, a.axis[2]));
    up = unit(up);
    const V3 side = {a.axis[1] * up[2] - a.axis[2] * up[1], a.axis[2] * up[0] - a.axis[0] * up[2], a.axis[0] * up[1] - a.axis[1] * up[0]};
    const double outer = 0.5;  // outer_radius_mm of both vessels in the scene
    auto nearestNode = [&](const QString& vessel, const V3& p) {
        V3 best{};
        double bestD = 1e300;
        for (const QJsonValue& v : objects.value(vessel).toArray()) {
            const V3 q = vec(v);
            const double d = dot(sub(q, p), sub(q, p));
            if (d < bestD) bestD = d, best = q;
        }
        return best;
    };
    std::vector<double> gaps;
    for (double deg : positionsDeg) {
        const double t = deg * std::numbers::pi / 180.0;
        const V3 dir = add(scaled(up, std::cos(t)), scaled(side, std::sin(t)));
        const V3 pa = nearestNode("vessel_a", add(a.cut, scaled(dir, outer)));
        const V3 pb = nearestNode("vessel_b", add(b.cut, scaled(dir, outer)));
        gaps.push_back(std::sqrt(dot(sub(pa, pb), sub(pa, pb))));
    }
    return gaps;
}

void TstAnastomosis::expertStitchesPerpendicularAtTheBite()
{
    QFETCH(QStringList, extra);
    QTemporaryDir dir;
    const QString dump = dir.filePath("state.json");
    const QJsonObject run = runPilot(QStringLiteral("expert"), extra + QStringList{"--dump-state", dump});
    const QJsonObject m = run.value("metrics").toObject();
    QVERIFY2(m.value("stitches").toInt() >= 3, qPrintable(QString("%1 stitches").arg(m.value("stitches").toInt())));
    for (double e : numbers(m, "entry_angle_error_deg")) QVERIFY2(e < 10.0, qPrintable(QString("entry %1 deg").arg(e)));
    // Bites of 2-3 wall thicknesses (0.25-0.375 mm) on both sides.
    for (const char* key : {"bite_mm", "bite_second_mm"})
        for (double b : numbers(m, key)) QVERIFY2(b > 0.2 && b < 0.42, qPrintable(QString("%1 %2 mm").arg(key).arg(b)));
    QCOMPARE(m.value("back_wall_catches").toInt(), 0);
    QCOMPARE(m.value("thread_breaks").toInt(), 0);
    checkNoOtherNeverEvent(run);
    // Nor strains it past its damage strain (0.3) anywhere: the tools stay out of the walls.
    QCOMPARE(m.value("tissue_over_strain_events").toInt(), 0);
    QCOMPARE(eventCount(run, "tissue_over_strain"), 0);
    QVERIFY2(m.value("max_tissue_strain").toDouble() < 0.3, qPrintable(QString("max strain %1").arg(m.value("max_tissue_strain").toDouble())));
    QVERIFY(run.value("valid").toBool());
    checkAgainstEvents(run);
    // The end gap at each stitch, against the dumped geometry (within 0.01 mm).
    const std::vector<double> gaps = numbers(m, "end_gap_mm"), where = numbers(m, "stitch_position_deg");
    QCOMPARE(gaps.size(), where.size());
    const std::vector<double> fromDump = endGapsFromDump(run, dump, where);
    for (std::size_t k = 0; k < gaps.size(); ++k) {
        qInfo("stitch %d at %.1f deg: end gap %.4f mm (dump %.4f)", int(k), where[k], gaps[k], fromDump[k]);
        QVERIFY2(std::abs(gaps[k] - fromDump[k]) < 0.01,
                 qPrintable(QString("stitch %1: end gap %2 mm, dump %3").arg(k).arg(gaps[k]).arg(fromDump[k])));
    }
    // Drawn together: closed to under one wall thickness (0.125 mm) at every stitch.
    double widest = 0.0;
    for (double g : gaps) widest = std::max(widest, g);
    QEXPECT_FAIL("", "the ends are not drawn together: no knot is tied (issue 7; docs/suture.md, Knot tying)", Continue);
    QVERIFY2(widest < 0.125, qPrintable(QString("widest end gap %1 mm").arg(widest)));
}

void TstAnastomosis::eachNoviceIsFlaggedByItsMetric_data()
{
    QTest::addColumn<QString>("pilot");
    QTest::newRow("oblique") << "novice-oblique";
    QTest::newRow("big bite") << "novice-big-bite";
    QTest::newRow("back wall") << "novice-back-wall";
    QTest::newRow("break") << "novice-break";
}

void TstAnastomosis::eachNoviceIsFlaggedByItsMetric()
{
    QFETCH(QString, pilot);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QJsonObject run = runPilot(firstStitchOnly(pilot, dir));
    const QJsonObject m = run.value("metrics").toObject();
    // The never-events, and the expert's bite (2.5 wall thicknesses of 0.125 mm).
    const bool oblique = [&] {
        for (double e : numbers(m, "entry_angle_error_deg")) if (e > 20.0) return true;
        for (double e : numbers(m, "needle_entry_angle_error_deg")) if (e > 20.0) return true;
        return false;
    }();
    const bool bigBite = [&] {
        for (double b : numbers(m, "bite_mm")) if (b > 1.5 * 0.3125) return true;
        return false;
    }();
    const bool backWall = m.value("back_wall_catches").toInt() > 0;
    const bool broke = m.value("thread_breaks").toInt() > 0;
    QCOMPARE(oblique, pilot == "novice-oblique");
    QCOMPARE(bigBite, pilot == "novice-big-bite");
    QCOMPARE(backWall, pilot == "novice-back-wall");
    QCOMPARE(broke, pilot == "novice-break");
    checkNoOtherNeverEvent(run);
    checkAgainstEvents(run);
}

QTEST_GUILESS_MAIN(TstAnastomosis)
#include "tst_anastomosis.moc"
