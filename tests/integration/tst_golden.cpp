// Golden recordings: replaying each kept recording gives the metrics kept with
// it. Numbers compare to 1e-9 relative (a replay is bit-identical on one
// build; the margin only absorbs compiler differences, far below any change a
// physics edit makes to a score).
#include "cli_runner.h"
#include "golden_runs.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QtTest>

#include <cmath>

namespace {

const QString kDir = QStringLiteral(MICROSIM_SOURCE_DIR "/tests/data/golden/");

bool sameValue(const QJsonValue& a, const QJsonValue& b, const QString& where, QString* why)
{
    if (a.isDouble() && b.isDouble()) {
        const double x = a.toDouble(), y = b.toDouble();
        if (std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) return true;
        *why = QStringLiteral("%1: %2, golden %3").arg(where).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
        return false;
    }
    if (a.isArray() && b.isArray()) {
        const QJsonArray p = a.toArray(), q = b.toArray();
        if (p.size() != q.size()) {
            *why = QStringLiteral("%1: %2 entries, golden %3").arg(where).arg(p.size()).arg(q.size());
            return false;
        }
        for (int i = 0; i < p.size(); ++i)
            if (!sameValue(p[i], q[i], QStringLiteral("%1[%2]").arg(where).arg(i), why)) return false;
        return true;
    }
    if (a != b) {
        *why = QStringLiteral("%1 differs").arg(where);
        return false;
    }
    return true;
}

// The run's arguments as kept in the file: paths inside the source tree relative
// to it, so a clone elsewhere reads the same table.
QJsonArray portable(const QStringList& args)
{
    QJsonArray out;
    for (const QString& a : args) {
        QString p = a;
        p.replace(QStringLiteral(MICROSIM_SOURCE_DIR), QStringLiteral("<source>"));
        out.append(p);
    }
    return out;
}

}  // namespace

class TstGolden : public QObject {
    Q_OBJECT
private slots:
    void replayGivesTheKeptMetrics_data();
    void replayGivesTheKeptMetrics();
};

void TstGolden::replayGivesTheKeptMetrics_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QStringList>("args");
    for (const GoldenRun& g : goldenRuns()) QTest::newRow(qPrintable(g.name)) << g.name << g.args;
}

void TstGolden::replayGivesTheKeptMetrics()
{
    QFETCH(QString, name);
    QFETCH(QStringList, args);
    const QString rec = kDir + name + QStringLiteral(".msimrec"), kept = kDir + name + QStringLiteral(".json");
    if (qEnvironmentVariableIsSet("MICROSIM_UPDATE_GOLDEN")) {
        QDir().mkpath(kDir);
        const CliResult r = runCli(QStringList{"run"} + args + QStringList{"--record", rec, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject doc = parseJson(r);
        QFile f(kept);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(QJsonObject{{"run", portable(args)},
                                          {"metrics", doc.value("metrics")},
                                          {"state_hash", doc.value("state_hash")},
                                          {"valid", doc.value("valid")}})
                    .toJson(QJsonDocument::Indented));
        return;
    }
    QFile f(kept);
    QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(kept + QStringLiteral(": missing (MICROSIM_UPDATE_GOLDEN=1 makes it)")));
    const QJsonObject golden = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(golden.value("run").toArray(), portable(args));  // the table and the files agree
    const CliResult r = runCli({"replay", rec, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject doc = parseJson(r);
    const QJsonObject metrics = doc.value("metrics").toObject(), goldenMetrics = golden.value("metrics").toObject();
    // Every kept score must come out the same; a metric added since is no change to a score.
    for (const QString& key : goldenMetrics.keys()) {
        QVERIFY2(metrics.contains(key), qPrintable(name + QStringLiteral(": metric '") + key + QStringLiteral("' is gone")));
        QString why;
        QVERIFY2(sameValue(metrics.value(key), goldenMetrics.value(key), key, &why), qPrintable(name + QStringLiteral(": ") + why));
    }
    QCOMPARE(doc.value("valid"), golden.value("valid"));
}

QTEST_GUILESS_MAIN(TstGolden)
#include "tst_golden.moc"
