// The shipped knot-tying autopilots load into KnotTyingAutopilot programs of
// the throws they name; a bad throw is refused naming its field.
#include <curriculum/autopilot_loader.h>

#include <simcore/runtime/knot_tying_autopilot.h>

#include <QtTest>

class TstKnotTyingLoader : public QObject {
    Q_OBJECT
private slots:
    void shippedProgramsLoad_data();
    void shippedProgramsLoad();
    void badThrowIsRefused();
};

void TstKnotTyingLoader::shippedProgramsLoad_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QList<int>>("wraps");
    QTest::newRow("single") << "tie-single" << QList<int>{1};
    QTest::newRow("surgeons") << "tie-surgeons" << QList<int>{2};
    QTest::newRow("square") << "tie-square" << QList<int>{2, 1, 1};
    QTest::newRow("granny") << "tie-granny" << QList<int>{2, 1};
}

void TstKnotTyingLoader::shippedProgramsLoad()
{
    QFETCH(QString, name);
    QFETCH(QList<int>, wraps);
    QVERIFY(curriculum::builtInAutopilotNames().contains(name));
    const curriculum::LoadedAutopilot a = curriculum::loadAutopilot(name);
    QCOMPARE(a.name, name);
    const auto* pilot = dynamic_cast<const simcore::KnotTyingAutopilot*>(a.pilot.get());
    QVERIFY(pilot);
    // The file's timings are the defaults: its clock is the sum of its throws.
    const simcore::KnotTyingDef d;
    double end = d.settle_s;
    for (int w : wraps) end += simcore::throwDuration_s(d, w);
    QCOMPARE(pilot->end_s(), end);
}

void TstKnotTyingLoader::badThrowIsRefused()
{
    const QByteArray json = R"({"format_version": 1, "name": "t", "type": "knot_tying", "throws": [{"wraps": 1, "winding": 0}]})";
    try {
        curriculum::parseAutopilot(QStringLiteral("t.json"), json);
        QFAIL("accepted a throw without a winding sense");
    } catch (const curriculum::LoadError& e) {
        QVERIFY2(e.field().contains(QStringLiteral("winding")), qPrintable(e.message()));
    }
}

QTEST_GUILESS_MAIN(TstKnotTyingLoader)
#include "tst_knot_tying_loader.moc"
