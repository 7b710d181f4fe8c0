// The heads-up strip shows what it is given, in words a trainee reads; the help
// panel lists every binding; the stereo selector asks for a mode.
#include <ui/hud/help_panel.h>
#include <ui/hud/hud_panel.h>
#include <ui/viewport/instrument_command.h>
#include <ui/viewport/instrument_input.h>

#include <QComboBox>
#include <QKeyEvent>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

class TstHudPanel : public QObject {
    Q_OBJECT
private slots:
    void showsValues();
    void stereoSelectorRequestsMode();
    void helpListsBindings();
    void keysBecomeInstrumentCommands();
};

namespace {
QString text(const QWidget& w, const char* name) { return w.findChild<QLabel*>(QString::fromLatin1(name))->text(); }
}  // namespace

void TstHudPanel::showsValues()
{
    ui::HudPanel hud;
    hud.setGuidedStep(QStringLiteral("Grasp the adventitia"));
    hud.setMetrics({{QStringLiteral("Time"), QStringLiteral("12 s")}, {QStringLiteral("Path"), QStringLiteral("34 mm")}});
    hud.setDisplayRate(58.4, 29.6);
    hud.setSimulationRate(1000, 2.25);
    hud.setTrackerStatus(1, ui::TrackerStatus::Lost);
    QVERIFY(text(hud, "hudStep").contains(QStringLiteral("Grasp the adventitia")));
    QVERIFY(text(hud, "hudMetrics").contains(QStringLiteral("Time: 12 s")));
    QVERIFY(text(hud, "hudMetrics").contains(QStringLiteral("Path: 34 mm")));
    QVERIFY2(text(hud, "hudDisplayRate").contains(QStringLiteral("58")) && text(hud, "hudDisplayRate").contains(QStringLiteral("30")),
             qPrintable(text(hud, "hudDisplayRate")));
    QVERIFY(text(hud, "hudSimulation").contains(QStringLiteral("1000")));
    QVERIFY(text(hud, "hudSimulation").contains(QStringLiteral("2.3")));  // lag, 0.1 ms
    QVERIFY(text(hud, "hudTracker0").contains(ui::HudPanel::trackerStatusText(ui::TrackerStatus::MouseKeyboard)));
    QVERIFY(text(hud, "hudTracker1").contains(ui::HudPanel::trackerStatusText(ui::TrackerStatus::Lost)));
    hud.setSimulationStopped();
    QVERIFY(!text(hud, "hudSimulation").contains(QStringLiteral("1000")));
}

void TstHudPanel::stereoSelectorRequestsMode()
{
    ui::HudPanel hud;
    QSignalSpy spy(&hud, &ui::HudPanel::stereoModeRequested);
    auto* combo = hud.findChild<QComboBox*>(QStringLiteral("hudStereoMode"));
    QCOMPARE(combo->count(), 5);
    const int anaglyph = combo->findData(int(ui::StereoMode::Anaglyph));
    emit combo->activated(anaglyph);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.first().at(0).value<ui::StereoMode>(), ui::StereoMode::Anaglyph);
}

void TstHudPanel::helpListsBindings()
{
    ui::HelpPanel help;
    const QString table = help.findChild<QLabel*>(QStringLiteral("helpBindings"))->text();
    const auto bindings = ui::InstrumentInput::bindings();
    QVERIFY(bindings.size() >= 10);
    for (const auto& [keys, action] : bindings) {
        QVERIFY2(table.contains(keys.toHtmlEscaped()), qPrintable(keys));
        QVERIFY2(table.contains(action.toHtmlEscaped()), qPrintable(action));
    }
}

void TstHudPanel::keysBecomeInstrumentCommands()
{
    ui::InstrumentInput input;
    input.setViewAxes({1, 0, 0}, {0, 1, 0}, {0, 0, -1});
    QSignalSpy spy(&input, &ui::InstrumentInput::command);
    QVERIFY(input.handleKey(QKeyEvent(QEvent::KeyPress, Qt::Key_2, Qt::NoModifier)));
    QCOMPARE(input.activeInstrument(), 1);
    QVERIFY(input.handleKey(QKeyEvent(QEvent::KeyPress, Qt::Key_Right, Qt::NoModifier)));
    QVERIFY(input.handleKey(QKeyEvent(QEvent::KeyPress, Qt::Key_PageUp, Qt::ShiftModifier)));
    QVERIFY(input.handleKey(QKeyEvent(QEvent::KeyPress, Qt::Key_O, Qt::NoModifier)));
    QVERIFY(!input.handleKey(QKeyEvent(QEvent::KeyPress, Qt::Key_Z, Qt::NoModifier)));
    QCOMPARE(spy.count(), 3);
    const auto right = spy.at(0).at(0).value<ui::InstrumentCommand>();
    QCOMPARE(right.instrument, 1);
    QVERIFY(qFuzzyCompare(right.translation_mm.x(), float(ui::InstrumentInput::kStep_mm)));
    const auto up = spy.at(1).at(0).value<ui::InstrumentCommand>();
    QVERIFY(qFuzzyCompare(up.translation_mm.z(), float(ui::InstrumentInput::kFineStep_mm)));  // towards the microscope: +z
    const auto open = spy.at(2).at(0).value<ui::InstrumentCommand>();
    QVERIFY(qFuzzyCompare(open.jawOpening_rad, ui::InstrumentInput::kJawStep_rad));
}

QTEST_MAIN(TstHudPanel)
#include "tst_hud_panel.moc"
