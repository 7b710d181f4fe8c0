// Tracker script files into simcore::ScriptDef, and bad input named by field.
#include <curriculum/script_loader.h>

#include <QtTest>

class TstScriptLoader : public QObject {
    Q_OBJECT
private slots:
    void parsesADocumentedScript();
    void badInputNamesFieldAndReason_data();
    void badInputNamesFieldAndReason();
    void missingFileIsReported();
};

void TstScriptLoader::parsesADocumentedScript()
{
    const QByteArray json = R"({
      "format_version": 1,
      "interpolation": "catmull_rom",
      "sample_rate_hz": 120,
      "instruments": [
        {"instrument": "right", "keyframes": [
          {"t_s": 0.0, "position_mm": {"x": 1, "y": 2, "z": 3}, "jaw": 1.0},
          {"t_s": 0.5, "position_mm": {"x": 1.5, "y": 2, "z": 2.5}, "orientation": {"w": 0.7071, "x": 0, "y": 0, "z": 0.7071}, "jaw": 0.0}
        ]},
        {"instrument": "left", "keyframes": [{"t_s": 0.2, "position_mm": {"x": -1, "y": 0, "z": 0}}]}
      ]})";
    const auto s = curriculum::parseScript(QStringLiteral("inline"), json);
    QCOMPARE(s.def.interpolation, simcore::ScriptDef::Interpolation::CatmullRom);
    QCOMPARE(s.def.sampleRate_hz, 120.0);
    QCOMPARE(int(s.def.instruments.size()), 2);
    const auto& r = s.def.instruments[0];
    QCOMPARE(r.instrument, simcore::Instrument::Right);
    QCOMPARE(int(r.keyframes.size()), 2);
    QCOMPARE(r.keyframes[1].time_s, 0.5);
    QCOMPARE(r.keyframes[1].jaw, 0.0);
    QVERIFY(std::abs(r.keyframes[1].pose.orientation.norm() - 1.0) < 1e-15);
    QVERIFY(r.keyframes[0].pose.position_mm == simcore::Vec3(1, 2, 3));
    QCOMPARE(s.def.instruments[1].keyframes[0].jaw, 1.0);  // default: open
    QCOMPARE(s.contentHash.size(), 64);
    QCOMPARE(simcore::scriptEnd_s(s.def), 0.5);
}

void TstScriptLoader::badInputNamesFieldAndReason_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reasonContains");
    const QByteArray head = R"({"format_version": 1, "instruments": [)";
    QTest::newRow("newer format") << QByteArray(R"({"format_version": 2, "instruments": []})") << "format_version" << "newer";
    QTest::newRow("no instruments") << QByteArray(R"({"format_version": 1, "instruments": []})") << "instruments" << "at least one";
    QTest::newRow("bad interpolation") << QByteArray(R"({"format_version": 1, "interpolation": "cubic", "instruments": []})")
                                       << "interpolation" << "catmull_rom";
    QTest::newRow("bad instrument") << head + R"({"instrument": "middle", "keyframes": []}]})" << "instruments[0].instrument" << "left or right";
    QTest::newRow("times not increasing")
        << head + R"({"instrument": "left", "keyframes": [{"t_s": 1, "position_mm": {"x":0,"y":0,"z":0}}, {"t_s": 1, "position_mm": {"x":0,"y":0,"z":0}}]}]})"
        << "instruments[0].keyframes[1].t_s" << "later";
    QTest::newRow("jaw out of range")
        << head + R"({"instrument": "left", "keyframes": [{"t_s": 0, "jaw": 2, "position_mm": {"x":0,"y":0,"z":0}}]}]})"
        << "instruments[0].keyframes[0].jaw" << "";
    QTest::newRow("not a unit quaternion")
        << head + R"({"instrument": "left", "keyframes": [{"t_s": 0, "orientation": {"w": 2, "x": 0, "y": 0, "z": 0}, "position_mm": {"x":0,"y":0,"z":0}}]}]})"
        << "instruments[0].keyframes[0].orientation" << "unit quaternion";
    QTest::newRow("position missing") << head + R"({"instrument": "left", "keyframes": [{"t_s": 0}]}]})"
                                      << "instruments[0].keyframes[0].position_mm" << "missing";
}

void TstScriptLoader::badInputNamesFieldAndReason()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, field);
    QFETCH(QString, reasonContains);
    try {
        curriculum::parseScript(QStringLiteral("bad.json"), json);
        QFAIL("no LoadError");
    } catch (const curriculum::LoadError& e) {
        QCOMPARE(e.file(), QStringLiteral("bad.json"));
        QCOMPARE(e.field(), field);
        QVERIFY2(e.reason().contains(reasonContains), qPrintable(e.reason()));
    }
}

void TstScriptLoader::missingFileIsReported()
{
    QVERIFY_THROWS_EXCEPTION(curriculum::LoadError, curriculum::loadScript(QStringLiteral("/nonexistent/script.json")));
}

QTEST_GUILESS_MAIN(TstScriptLoader)
#include "tst_script_loader.moc"
