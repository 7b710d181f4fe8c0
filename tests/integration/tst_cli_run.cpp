// `microsim-cli run` and `replay` used as scripts use them: the JSON document's
// keys, identical results on one thread and on threaded stages, a recording
// that replays to the same document, the dumped state, and clear refusals.
#include "cli_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

class TstCliRun : public QObject {
    Q_OBJECT
private slots:
    void scriptedRunPrintsTheDocument();
    void threadedRunAndReplayAreIdentical();
    void dumpStateHoldsEveryObject();
    void everyShippedSceneRuns();
    void autopilotRunGraspsTheVessel();
    void jitteredRunReplaysTheSamePlacement();
    void runRecordsAnAttemptOnlyWithUser();
    void badArgumentsAreRefused();
    void badSceneFileIsNamed();
};

namespace {

const QString kScript = QStringLiteral(MICROSIM_SOURCE_DIR "/tests/data/scripts/grab-lift-poke.json");

QStringList scriptedRun(const QStringList& extra = {}, const QString& seconds = QStringLiteral("4"))
{
    return QStringList{QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"),
                       QStringLiteral("--script"), kScript, QStringLiteral("--seconds"), seconds, QStringLiteral("--json")}
           + extra;
}

}  // namespace

void TstCliRun::scriptedRunPrintsTheDocument()
{
    const CliResult r = runCli(scriptedRun());
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = parseJson(r);
    for (const char* key : {"metrics", "events", "state_hash", "steps", "valid", "invalid_reasons"}) QVERIFY2(o.contains(key), key);
    QCOMPARE(o.value("steps").toInt(), 4000);
    QCOMPARE(o.value("valid").toBool(), true);
    QVERIFY(o.value("invalid_reasons").toArray().isEmpty());
    QCOMPARE(o.value("state_hash").toString().size(), 16);
    const QJsonObject m = o.value("metrics").toObject();
    QCOMPARE(m.value("time_s").toDouble(), 4.0);
    QVERIFY(m.value("path_length_left_mm").toDouble() > 2.5);
    const QJsonArray ev = o.value("events").toArray();
    QVERIFY(!ev.isEmpty());
    double last = 0.0;
    int grasps = 0;
    for (const QJsonValue& v : ev) {
        const QJsonObject e = v.toObject();
        QVERIFY(e.contains("t") && e.contains("type"));
        QVERIFY(e.value("t").toDouble() >= last);  // in step order
        last = e.value("t").toDouble();
        if (e.value("type").toString() == QLatin1String("grasp")) {
            ++grasps;
            QCOMPARE(e.value("instrument").toString(), QStringLiteral("forceps_left"));
            QCOMPARE(e.value("object").toString(), QStringLiteral("vessel_a"));
        }
    }
    QCOMPARE(grasps, 1);
}

void TstCliRun::threadedRunAndReplayAreIdentical()
{
    QTemporaryDir dir;
    const QString rec = dir.filePath(QStringLiteral("attempt.msimrec"));
    const CliResult one = runCli(scriptedRun({QStringLiteral("--record"), rec}));
    const CliResult three = runCli(scriptedRun({QStringLiteral("--threads"), QStringLiteral("3")}));
    QCOMPARE(one.exitCode, 0);
    QCOMPARE(three.exitCode, 0);
    QCOMPARE(parseJson(three), parseJson(one));
    const CliResult replay = runCli({QStringLiteral("replay"), rec, QStringLiteral("--json")});
    QCOMPARE(replay.exitCode, 0);
    QCOMPARE(parseJson(replay), parseJson(one));
    QVERIFY(replay.err.isEmpty());
}

void TstCliRun::dumpStateHoldsEveryObject()
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("state.json"));
    const CliResult r = runCli({QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"),
                                QStringLiteral("--seconds"), QStringLiteral("0.05"), QStringLiteral("--dump-state"), out});
    QCOMPARE(r.exitCode, 0);
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject state = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonArray nodes = state.value("objects").toObject().value("vessel_a").toArray();
    QCOMPARE(nodes.size(), 2 * 30 * 24);  // hulls x rings x nodes per ring of the scene file
    // The clamped first ring stays at the scene's origin plane x = -6 mm.
    QCOMPARE(nodes.first().toArray().size(), 3);
    QCOMPARE(nodes.first().toArray().at(0).toDouble(), -6.0);
}

void TstCliRun::runRecordsAnAttemptOnlyWithUser()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("microsim.sqlite"));
    // Without --user nothing is recorded, not even a database file is made.
    const CliResult plain = runCli(scriptedRun({QStringLiteral("--db"), db}, QStringLiteral("0.1")));
    QCOMPARE(plain.exitCode, 0);
    QVERIFY(!QFile::exists(db));

    QCOMPARE(runCli({"--db", db, "user", "add", "admin", "--role", "admin", "--password-stdin"}, "correct horse battery\n").exitCode, 0);
    QCOMPARE(runCli({"--db", db, "user", "add", "alice", "--role", "trainee", "--cohort", "c1", "--password-stdin"},
                    "alice's long password\n").exitCode, 0);
    const CliResult unknown = runCli(scriptedRun({QStringLiteral("--db"), db, QStringLiteral("--user"), QStringLiteral("bob")}));
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(QString::fromUtf8(unknown.err).contains(QLatin1String("bob")), unknown.err.constData());

    const CliResult run = runCli(scriptedRun({QStringLiteral("--db"), db, QStringLiteral("--user"), QStringLiteral("alice")}));
    QCOMPARE(run.exitCode, 0);
    QJsonObject report = parseJson(run);
    const qint64 id = report.value("attempt_id").toInteger();
    QVERIFY(id > 0);
    const QJsonArray list = QJsonDocument::fromJson(runCli({"--db", db, "attempts", "list", "--json"}).out).array();
    QCOMPARE(list.size(), 1);
    const QJsonObject a = list.first().toObject();
    QCOMPARE(a.value("id").toInteger(), id);
    QCOMPARE(a.value("user").toString(), QStringLiteral("alice"));
    QCOMPARE(a.value("scene").toString(), QStringLiteral("vessel-handling"));
    QCOMPARE(a.value("state").toString(), QStringLiteral("completed"));
    QCOMPARE(a.value("valid").toBool(), true);
    QCOMPARE(a.value("events").toInt(), report.value("events").toArray().size());

    // The stored recording replays to the same document.
    const CliResult replay = runCli({"replay", "--db", db, "--attempt", QString::number(id), "--json"});
    QCOMPARE(replay.exitCode, 0);
    report.remove(QStringLiteral("attempt_id"));
    QCOMPARE(parseJson(replay), report);
}

void TstCliRun::everyShippedSceneRuns()
{
    const QJsonObject list = parseJson(runCli({QStringLiteral("scene"), QStringLiteral("list"), QStringLiteral("--json")}));
    const QJsonArray scenes = list.value("scenes").toArray();
    QVERIFY(scenes.contains(QStringLiteral("end-to-end-1mm")) && scenes.contains(QStringLiteral("end-to-end-3mm")));
    for (const QJsonValue& v : scenes) {
        const CliResult r = runCli({QStringLiteral("run"), QStringLiteral("--scene"), v.toString(), QStringLiteral("--seconds"),
                                    QStringLiteral("0.02"), QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, qPrintable(v.toString() + ": " + r.err));
        const QJsonObject o = parseJson(r);
        QCOMPARE(o.value("steps").toInt(), 20);
        const QJsonArray stages = o.value("stages").toArray();
        QVERIFY2(stages.contains(QStringLiteral("tissue")), qPrintable(v.toString()));
        if (v.toString().startsWith(QLatin1String("end-to-end")))
            QCOMPARE(stages, (QJsonArray{QStringLiteral("tissue"), QStringLiteral("suture"), QStringLiteral("collision")}));
        // Nothing touched the scene: it starts settled, nothing tears, nothing is invalid.
        QCOMPARE(o.value("valid").toBool(), true);
        QCOMPARE(o.value("metrics").toObject().value("tissue_tears").toInt(), 0);
        QVERIFY(o.value("metrics").toObject().value("max_tissue_strain").toDouble() < 0.01);
    }
}

void TstCliRun::autopilotRunGraspsTheVessel()
{
    QTemporaryDir dir;
    const QString rec = dir.filePath(QStringLiteral("pilot.msimrec"));
    const CliResult r = runCli({QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"), QStringLiteral("--autopilot"),
                                QStringLiteral("grasp-lift"), QStringLiteral("--record"), rec, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = parseJson(r);
    QCOMPARE(o.value("steps").toInt(), 6800);  // the autopilot's motion: 1.5 + 1 + 0.4 + 1 + 1 + 0.4 + 1.5 s
    QCOMPARE(o.value("valid").toBool(), true);
    QStringList types;
    for (const QJsonValue& v : o.value("events").toArray()) types << v.toObject().value("type").toString();
    QCOMPARE(types.count(QStringLiteral("grasp")), 1);
    QCOMPARE(types.count(QStringLiteral("release")), 1);
    QCOMPARE(types.count(QStringLiteral("tissue_tear")), 0);
    // The recording holds the autopilot's samples: the replay needs no autopilot.
    const CliResult replay = runCli({QStringLiteral("replay"), rec, QStringLiteral("--json")});
    QCOMPARE(replay.exitCode, 0);
    QCOMPARE(parseJson(replay), o);
    const CliResult unknown = runCli({QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"),
                                      QStringLiteral("--autopilot"), QStringLiteral("no-such-pilot")});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(QString::fromUtf8(unknown.err).contains(QLatin1String("no-such-pilot")));
}

void TstCliRun::jitteredRunReplaysTheSamePlacement()
{
    QTemporaryDir dir;
    const QString rec = dir.filePath(QStringLiteral("jitter.msimrec"));
    const QStringList args{QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"), QStringLiteral("--autopilot"),
                           QStringLiteral("grasp-lift"), QStringLiteral("--jitter"), QStringLiteral("7"), QStringLiteral("--json")};
    const CliResult r = runCli(args + QStringList{QStringLiteral("--record"), rec});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = parseJson(r);
    const QJsonObject jitter = o.value("jitter").toObject();
    QCOMPARE(jitter.value("seed").toString(), QStringLiteral("7"));
    const QJsonArray vessels = jitter.value("vessels").toArray();
    QCOMPARE(vessels.size(), 1);
    const QJsonObject shift = vessels[0].toObject().value("shift_mm").toObject();
    const double moved = std::hypot(shift.value("x").toDouble(), shift.value("y").toDouble(), shift.value("z").toDouble());
    QVERIFY(moved > 0.0 && moved <= 0.2);
    QVERIFY(vessels[0].toObject().value("turn_deg").toDouble() <= 5.0);
    // The autopilot looks at the moved vessel: it still grasps once and lets go.
    QStringList types;
    for (const QJsonValue& v : o.value("events").toArray()) types << v.toObject().value("type").toString();
    QCOMPARE(types.count(QStringLiteral("grasp")), 1);
    QCOMPARE(types.count(QStringLiteral("release")), 1);
    QCOMPARE(o.value("valid").toBool(), true);
    // Another seed is another placement, so another end state; the recording knows its seed.
    const CliResult other = runCli({QStringLiteral("run"), QStringLiteral("--scene"), QStringLiteral("vessel-handling"), QStringLiteral("--script"),
                                    kScript, QStringLiteral("--seconds"), QStringLiteral("0.05"), QStringLiteral("--jitter"),
                                    QStringLiteral("8"), QStringLiteral("--json")});
    QCOMPARE(other.exitCode, 0);
    QVERIFY(parseJson(other).value("jitter").toObject().value("vessels").toArray()[0].toObject().value("shift_mm") != shift);
    const CliResult replay = runCli({QStringLiteral("replay"), rec, QStringLiteral("--json")});
    QVERIFY2(replay.exitCode == 0, replay.err.constData());
    QCOMPARE(parseJson(replay), o);
}

void TstCliRun::badArgumentsAreRefused()
{
    struct Case {
        QStringList args;
        const char* says;
    };
    const QList<Case> cases = {
        {{"run", "--seconds", "1"}, "exactly one of --scene and --lesson"},
        {{"run", "--scene", "vessel-handling"}, "needs --seconds"},
        {{"run", "--scene", "vessel-handling", "--seconds", "-2"}, "--seconds"},
        {{"run", "--scene", "vessel-handling", "--seconds", "1", "--threads", "0"}, "--threads"},
        {{"run", "--scene", "vessel-handling", "--seconds", "1", "--jitter", "-3"}, "--jitter"},
        {{"run", "--scene", "vessel-handling", "--igtl", "localhost:18944"}, "needs --seconds"},
        {{"run", "--scene", "no-such-scene", "--seconds", "1"}, "no-such-scene"},
        {{"run", "--scene", "vessel-handling", "--script", "/nonexistent/s.json"}, "/nonexistent/s.json"},
        {{"replay", "/nonexistent/r.msimrec"}, "/nonexistent/r.msimrec"},
    };
    for (const Case& c : cases) {
        const CliResult r = runCli(c.args);
        QVERIFY2(r.exitCode == 2, qPrintable(c.args.join(' ') + " gave " + QString::number(r.exitCode)));
        QVERIFY2(r.out.isEmpty(), qPrintable(c.args.join(' ')));
        QVERIFY2(QString::fromUtf8(r.err).contains(QLatin1String(c.says)), qPrintable(c.args.join(' ') + ": " + r.err));
    }
}

void TstCliRun::badSceneFileIsNamed()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("scene.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format_version": 1, "name": "x", "objects": [
        {"name": "v", "type": "vessel"},
        {"name": "f", "type": "instrument", "tool": "forceps", "hand": "left"}],
        "interactions": [{"a": "f", "b": "ghost"}]})");
    f.close();
    const CliResult r = runCli({QStringLiteral("run"), QStringLiteral("--scene"), path, QStringLiteral("--seconds"), QStringLiteral("1")});
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(path) && err.contains(QLatin1String("interactions[0].b")) && err.contains(QLatin1String("ghost")), qPrintable(err));
}

QTEST_GUILESS_MAIN(TstCliRun)
#include "tst_cli_run.moc"
