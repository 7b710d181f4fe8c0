// microsim-cli used as scripts use it: exit codes, one JSON document on stdout,
// messages on stderr naming the file, field and reason.
#include "cli_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

class TstCliBasics : public QObject {
    Q_OBJECT
private slots:
    void versionJson();
    void sceneInfoOfLesson();
    void sceneInfoOfSceneFile();
    void badSceneFileIsNamed();
    void unknownCommandIsUsageError();
};

void TstCliBasics::versionJson()
{
    const auto r = runCli({QStringLiteral("--version"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = parseJson(r);
    QCOMPARE(o.value("program").toString(), QStringLiteral("microsim-cli"));
    QVERIFY(QVersionNumber::fromString(o.value("version").toString()).majorVersion() >= 0);
    QVERIFY(!o.value("simcore_version").toString().isEmpty());
}

void TstCliBasics::sceneInfoOfLesson()
{
    const auto r = runCli({QStringLiteral("scene"), QStringLiteral("info"), QStringLiteral("handling-basics"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = parseJson(r);
    QCOMPARE(o.value("lesson").toObject().value("id").toString(), QStringLiteral("handling-basics"));
    QCOMPARE(o.value("scene").toObject().value("name").toString(), QStringLiteral("vessel-handling"));
    const QJsonArray objects = o.value("objects").toArray();
    // The vessel first, then the scene's two forceps.
    QCOMPARE(objects.size(), 3);
    QCOMPARE(objects.at(1).toObject().value("type").toString(), QStringLiteral("instrument"));
    QCOMPARE(objects.at(1).toObject().value("tool").toString(), QStringLiteral("forceps"));
    QCOMPARE(objects.at(2).toObject().value("hand").toString(), QStringLiteral("right"));
    const QJsonObject v = objects.at(0).toObject();
    QCOMPARE(v.value("type").toString(), QStringLiteral("vessel"));
    // 2 hulls x 30 rings x 24 nodes, the first ring of both hulls clamped
    QCOMPARE(v.value("nodes").toInt(), 1440);
    QCOMPARE(v.value("fixed_nodes").toInt(), 48);
    QCOMPARE(o.value("total_nodes").toInt(), 1440);
}

void TstCliBasics::sceneInfoOfSceneFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("two.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format_version": 1, "name": "two", "objects": [
        {"name": "a", "type": "vessel", "rings": 4, "nodes_per_ring": 8},
        {"name": "b", "type": "vessel", "rings": 5, "nodes_per_ring": 6, "origin_mm": {"x": 6, "y": 0, "z": 0}, "axis": {"x": -1, "y": 0, "z": 0}}]})");
    f.close();
    const auto r = runCli({QStringLiteral("scene"), QStringLiteral("info"), path, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = parseJson(r);
    QCOMPARE(o.value("total_nodes").toInt(), 2 * 4 * 8 + 2 * 5 * 6);
}

void TstCliBasics::badSceneFileIsNamed()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format_version": 1, "name": "bad", "objects": [{"name": "a", "type": "vessel", "nodes_per_ring": 2}]})");
    f.close();
    const auto r = runCli({QStringLiteral("scene"), QStringLiteral("info"), path, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(path) && err.contains(QStringLiteral("objects[0].nodes_per_ring")) && err.contains(QStringLiteral("at least 3")),
             qPrintable(err));
}

void TstCliBasics::unknownCommandIsUsageError()
{
    const auto r = runCli({QStringLiteral("frobnicate")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(QString::fromUtf8(r.err).contains(QStringLiteral("frobnicate")));
}

QTEST_GUILESS_MAIN(TstCliBasics)
#include "tst_cli_basics.moc"
