// Scene files into simcore definitions, and bad input named by file, field and reason.
#include <curriculum/scene_loader.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

class TstSceneLoader : public QObject {
    Q_OBJECT
private slots:
    void everyBuiltInSceneBuilds();
    void vesselHandlingMatchesItsFile();
    void sutureMediumIsRead();
    void badInputNamesFieldAndReason_data();
    void badInputNamesFieldAndReason();
    void missingFileIsReported();
};

void TstSceneLoader::everyBuiltInSceneBuilds()
{
    const QStringList names = curriculum::builtInSceneNames();
    QVERIFY(names.contains(QStringLiteral("vessel-handling")));
    for (const QString& n : names) {
        const auto s = curriculum::loadScene(n);
        QCOMPARE(QString::fromStdString(s.def.name), n);  // a scene file is named after its scene
        QCOMPARE(s.contentHash.size(), 64);
        for (const auto& v : s.def.vessels) QVERIFY(simcore::buildVessel(v.vessel).mesh.nodeCount() > 0);
    }
}

void TstSceneLoader::vesselHandlingMatchesItsFile()
{
    const auto s = curriculum::loadScene(QStringLiteral("vessel-handling"));
    QCOMPARE(int(s.def.vessels.size()), 1);
    const auto& v = s.def.vessels.front();
    QCOMPARE(QString::fromStdString(v.name), QStringLiteral("vessel_a"));
    QCOMPARE(v.vessel.outerRadius_mm, 0.5);
    QCOMPARE(v.vessel.wallThickness_mm, 0.125);
    QCOMPARE(v.vessel.rings, 30);
    QCOMPARE(v.vessel.nodesPerRing, 24);
    QCOMPARE(v.vessel.origin.x(), -6.0);
    QVERIFY(v.vessel.clampStart && !v.vessel.clampEnd);
}

// In air unless the scene says the field is irrigated: saline sinks 10-0 nylon at
// 0.24 mm/s (SutureDef::sinkSpeed_mm_per_s), and a knot let go there holds.
void TstSceneLoader::sutureMediumIsRead()
{
    const QByteArray head = R"({"format_version": 1, "name": "s", "objects": [{"name": "t", "type": "suture")";
    const auto air = curriculum::parseScene(QStringLiteral("air.json"), head + "}]}");
    QVERIFY(air.def.suture);
    QCOMPARE(air.def.suture->suture.sinkSpeed_mm_per_s, 0.0);
    const auto saline = curriculum::parseScene(QStringLiteral("saline.json"), head + R"(, "sink_speed_mm_per_s": 0.24}]})");
    QCOMPARE(saline.def.suture->suture.sinkSpeed_mm_per_s, 0.24);
    for (const auto& n : curriculum::builtInSceneNames()) {
        const auto s = curriculum::loadScene(n);
        if (s.def.suture) QCOMPARE(s.def.suture->suture.sinkSpeed_mm_per_s, 0.0);  // the shipped scenes are in air
    }
}

void TstSceneLoader::badInputNamesFieldAndReason_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reasonContains");
    const QByteArray head = R"({"format_version": 1, "name": "s", "objects": [)";
    QTest::newRow("not json") << QByteArray("{nope") << QString() << "not valid JSON";
    QTest::newRow("newer format") << QByteArray(R"({"format_version": 99, "name": "s", "objects": []})")
                                  << "format_version" << "newer";
    QTest::newRow("missing name") << QByteArray(R"({"format_version": 1, "objects": []})") << "name" << "missing";
    QTest::newRow("rings not integer") << head + R"({"name": "v", "type": "vessel", "rings": 2.5}]})"
                                       << "objects[0].rings" << "integer";
    QTest::newRow("rings too few") << head + R"({"name": "v", "type": "vessel", "rings": 1}]})"
                                   << "objects[0].rings" << "at least 2";
    QTest::newRow("wall too thick") << head + R"({"name": "v", "type": "vessel", "wall_thickness_mm": 0.7}]})"
                                    << "objects[0].wall_thickness_mm" << "less than outer_radius_mm";
    QTest::newRow("unknown type") << head + R"({"name": "v", "type": "sponge"}]})" << "objects[0].type" << "sponge";
    QTest::newRow("duplicate name") << head + R"({"name": "v", "type": "vessel"}, {"name": "v", "type": "vessel"}]})"
                                    << "objects[1].name" << "twice";
    QTest::newRow("thread path repeats a point")
        << head + R"({"name": "t", "type": "suture", "swage_mm": {"x": 1, "y": 0, "z": 0}, "path_mm": [{"x": 0, "y": 0, "z": 0}, {"x": 0, "y": 0, "z": 0}]}]})"
        << "objects[0].path_mm" << "point 1 repeats";
    QTest::newRow("sink speed negative") << head + R"({"name": "t", "type": "suture", "sink_speed_mm_per_s": -0.1}]})"
                                         << "objects[0].sink_speed_mm_per_s" << "at least 0";
    QTest::newRow("origin not object") << head + R"({"name": "v", "type": "vessel", "origin_mm": [0, 0, 0]}]})"
                                       << "objects[0].origin_mm" << "object";
}

void TstSceneLoader::badInputNamesFieldAndReason()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, field);
    QFETCH(QString, reasonContains);
    try {
        curriculum::parseScene(QStringLiteral("bad.json"), json);
        QFAIL("accepted");
    } catch (const curriculum::LoadError& e) {
        QCOMPARE(e.file(), QStringLiteral("bad.json"));
        QCOMPARE(e.field(), field);
        QVERIFY2(e.reason().contains(reasonContains), qPrintable(e.message()));
        QVERIFY(e.message().startsWith(QStringLiteral("bad.json")));
    }
}

void TstSceneLoader::missingFileIsReported()
{
    try {
        curriculum::loadScene(QStringLiteral("/nonexistent/scene.json"));
        QFAIL("accepted");
    } catch (const curriculum::LoadError& e) {
        QCOMPARE(e.file(), QStringLiteral("/nonexistent/scene.json"));
    }
}

QTEST_GUILESS_MAIN(TstSceneLoader)
#include "tst_scene_loader.moc"
