// microsim: the Qt Widgets shell. Wiring only: open the database, sign in, show
// the main window; or, with --scene, the login-free viewing mode (no database,
// no dialog) for documentation, demonstrations and tests.
#include <curriculum/autopilot_loader.h>
#include <curriculum/load_error.h>
#include <curriculum/scene_loader.h>
#include <db/account_repository.h>
#include <db/database.h>
#include <db/errors.h>
#include <db/log_file.h>
#include <simcore/definition_error.h>
#include <simcore/runtime/simulation.h>
#include <ui/damaged_database_dialog.h>
#include <ui/hud/hud_panel.h>
#include <ui/hud/viewer_window.h>
#include <ui/login_dialog.h>
#include <ui/main_window.h>
#include <ui/setup_dialog.h>
#include <ui/translations.h>
#include <ui/viewport/instrument_input.h>
#include <ui/viewport/runtime_snapshot_source.h>
#include <ui/viewport/static_snapshot_source.h>
#include <ui/viewport/viewport_widget.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QRegularExpression>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace {

struct ViewingOptions {
    QString scene;
    ui::StereoMode stereo = ui::StereoMode::Mono;
    QSize size{1280, 720};
    QString screenshot;
    int frames = 120;
    bool fpsReport = false;
    bool animate = false;
    QString autopilot;  // non-empty: simulate in real time, driven by this autopilot
    double eyeSeparation_mm = -1, convergence_mm = -1;
};

void printErr(const QString& s) { std::fprintf(stderr, "%s\n", qPrintable(s)); }

// Nice increment of the simulation's threads. Measured (docs/viewport.md, Frame
// pacing): a positive value did not raise the frame rate and let the machine's other
// processes starve the simulation of steps, so the display showed fewer new states.
// MICROSIM_SIM_NICE=N overrides, for measuring.
constexpr int kSimulationNice = 0;

int showViewer(const ViewingOptions& o, ui::SnapshotSource& source, ui::StaticSnapshotSource* editable);

// Renders the scene at rest with both instruments; after N displayed frames saves
// the last one and/or prints the fps report, then quits.
int runViewingMode(const ViewingOptions& o)
{
    simcore::RenderSnapshot snapshot;
    try {
        snapshot = simcore::restSnapshot(curriculum::loadScene(o.scene).def);
    } catch (const curriculum::LoadError& e) {
        printErr(QApplication::translate("main", "The scene cannot be loaded: %1").arg(e.message()));
        return 1;
    } catch (const simcore::DefinitionError& e) {
        printErr(QApplication::translate("main", "The scene is invalid: %1").arg(QString::fromUtf8(e.what())));
        return 1;
    }
    snapshot.instruments = simcore::defaultInstruments();
    // The vessels' lowest point: the mat the viewport draws lies 1 mm below it.
    double floor_z = 0.0;
    for (const simcore::RenderObject& obj : snapshot.objects)
        for (std::size_t i = 2; i < obj.positions.size(); i += 3) floor_z = std::min(floor_z, double(obj.positions[i]));
    snapshot.threads.push_back(simcore::restingSuture(snapshot.instruments[1], floor_z - 1.0));

    ui::StaticSnapshotSource source(std::move(snapshot));
    source.setAnimated(o.animate);
    return showViewer(o, source, &source);
}

// The scene simulated in real time, the instruments driven by an autopilot; the
// viewport draws the runtime's newest snapshot.
int runSimulatedView(const ViewingOptions& o)
{
    try {
        const curriculum::LoadedScene scene = curriculum::loadScene(o.scene);
        curriculum::LoadedAutopilot pilot = curriculum::loadAutopilot(o.autopilot);
        simcore::AutopilotFeed feed(*pilot.pilot);
        simcore::SimulationOptions so;
        so.loop.realtime = true;
        so.mode = simcore::StageMode::Threaded;
        so.loop.threadNice = kSimulationNice;
        if (qEnvironmentVariableIsSet("MICROSIM_SIM_NICE")) so.loop.threadNice = qEnvironmentVariableIntValue("MICROSIM_SIM_NICE");
        simcore::Simulation sim(scene.def, so, feed);
        feed.attach(sim);
        ui::RuntimeSnapshotSource source(sim.loop().snapshots());
        sim.loop().start();
        const int rc = showViewer(o, source, nullptr);
        sim.loop().stop();
        sim.loop().join();
        if (o.fpsReport) {
            // The simulation's side of the run, for the measurements (docs/viewport.md): how
            // far it kept up with the clock beside the renderer and what publishing cost.
            const simcore::LoopStats& st = sim.loop().stats();
            const double n = std::max<double>(1.0, double(st.snapshots));
            QJsonObject j{{QStringLiteral("time_s"), st.time_s},
                          {QStringLiteral("wall_s"), st.wallTime_s},
                          {QStringLiteral("steps"), double(st.steps)},
                          {QStringLiteral("max_lag_s"), st.maxLag_s},
                          {QStringLiteral("snapshots"), double(st.snapshots)},
                          {QStringLiteral("publish_ms_mean"), st.publishTime_s / n * 1e3},
                          {QStringLiteral("publish_ms_max"), st.maxPublish_s * 1e3},
                          {QStringLiteral("nice"), so.loop.threadNice}};
            std::fprintf(stderr, "%s\n", QJsonDocument(QJsonObject{{QStringLiteral("simulation"), j}}).toJson(QJsonDocument::Compact).constData());
        }
        return rc;
    } catch (const curriculum::LoadError& e) {
        printErr(QApplication::translate("main", "The scene or autopilot cannot be loaded: %1").arg(e.message()));
        return 1;
    } catch (const simcore::DefinitionError& e) {
        printErr(QApplication::translate("main", "The scene is invalid: %1").arg(QString::fromUtf8(e.what())));
        return 1;
    }
}

// The viewer window around a snapshot source; with --screenshot or --fps-report it
// renders the requested frames, reports and quits.
int showViewer(const ViewingOptions& o, ui::SnapshotSource& source, ui::StaticSnapshotSource* editable)
{
    ui::ViewerWindow window;
    ui::ViewportWidget* viewport = window.viewport();
    viewport->setFixedSize(o.size);
    viewport->setSnapshotSource(&source);
    if (editable)
        QObject::connect(viewport->instrumentInput(), &ui::InstrumentInput::command, editable, &ui::StaticSnapshotSource::apply);
    QObject::connect(viewport, &ui::ViewportWidget::stereoFallback, [](const QString& m) { printErr(m); });
    if (o.eyeSeparation_mm >= 0) viewport->setEyeSeparation(o.eyeSeparation_mm);
    if (o.convergence_mm > 0) viewport->setConvergenceDistance(o.convergence_mm);
    viewport->setStereoMode(o.stereo);
    window.hud()->setStereoMode(viewport->stereoMode());
    window.show();

    const bool batch = !o.screenshot.isEmpty() || o.fpsReport;
    if (!batch) return QApplication::exec();

    int shown = 0;
    int rc = 0;
    bool capturing = false;
    QObject::connect(viewport, &ui::ViewportWidget::frameDisplayed, viewport, [&](bool) {
        if (++shown == 10) viewport->resetFrameStats();  // leave out window setup and first uploads
        if (shown < o.frames + 10 || capturing) return;
        capturing = true;
        const ui::FpsReport report = viewport->fpsReport();
        if (o.fpsReport) {
            QJsonObject j{{QStringLiteral("fps_mean"), report.fps_mean},
                          {QStringLiteral("fps_p5"), report.fps_p5},
                          {QStringLiteral("frames"), report.frames}};
            std::fputs(QJsonDocument(j).toJson(QJsonDocument::Compact).constData(), stdout);
            std::fputs("\n", stdout);
            std::fflush(stdout);
        }
        if (o.screenshot.isEmpty()) {
            QApplication::quit();
            return;
        }
        QObject::connect(viewport, &ui::ViewportWidget::captured, viewport, [&](const QImage& image) {
            if (!image.convertToFormat(QImage::Format_RGB888).save(o.screenshot, "PNG")) {
                printErr(QApplication::translate("main", "Cannot write the screenshot %1").arg(o.screenshot));
                rc = 1;
            }
            QApplication::quit();
        });
        viewport->requestCapture();
    });
    QTimer::singleShot(180000, [&] {
        printErr(QApplication::translate("main", "No frames were rendered within 3 minutes."));
        rc = 1;
        QApplication::quit();
    });
    QApplication::exec();
    return rc;
}

}  // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("MicroSim"));
    QApplication::setOrganizationName(QStringLiteral("MicroSim"));
    QApplication::setApplicationVersion(QStringLiteral(MICROSIM_VERSION_STRING));

    // The help text is translated too: the language is wanted before the parser runs.
    QString lang;
    const QStringList args = QCoreApplication::arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--lang") && i + 1 < args.size()) lang = args[i + 1];
        else if (args[i].startsWith(QLatin1String("--lang="))) lang = args[i].mid(7);
    }
    ui::installTranslations(app, lang);

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("microsim", "MicroSim microvascular anastomosis simulator"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption dbOption(QStringLiteral("db"), QCoreApplication::translate("microsim", "Database file (default: the user's data directory)."),
                                      QStringLiteral("PATH"));
    const QCommandLineOption langOption(QStringLiteral("lang"), QCoreApplication::translate("microsim", "User interface language (en, de, es)."),
                                        QStringLiteral("LANG"));
    const QCommandLineOption sceneOption(QStringLiteral("scene"),
                                         QCoreApplication::translate("microsim", "Login-free viewing mode: show this scene (no database, no dialog)."),
                                         QStringLiteral("NAME"));
    const QCommandLineOption autopilotOption(QStringLiteral("autopilot"), QCoreApplication::translate("microsim", "Drive the instruments by this autopilot."),
                                             QStringLiteral("NAME"));
    const QCommandLineOption stereoOption(QStringLiteral("stereo"),
                                          QCoreApplication::translate("microsim", "mono, side-by-side, cross-eyed, anaglyph or quad-buffer."),
                                          QStringLiteral("MODE"), QStringLiteral("mono"));
    const QCommandLineOption sizeOption(QStringLiteral("size"), QCoreApplication::translate("microsim", "Viewport size in pixels (default 1280x720)."),
                                        QStringLiteral("WxH"), QStringLiteral("1280x720"));
    const QCommandLineOption screenshotOption(QStringLiteral("screenshot"), QCoreApplication::translate("microsim", "Save the last frame as PNG."),
                                              QStringLiteral("FILE"));
    const QCommandLineOption framesOption(QStringLiteral("frames"), QCoreApplication::translate("microsim", "Frames to render before the screenshot/report."),
                                          QStringLiteral("N"), QStringLiteral("120"));
    const QCommandLineOption fpsOption(QStringLiteral("fps-report"),
                                       QCoreApplication::translate("microsim", "Print only a JSON document {fps_mean, fps_p5, frames} on stdout."));
    const QCommandLineOption animateOption(QStringLiteral("animate"),
                                           QCoreApplication::translate("microsim", "Measurement load: ripple the vessels and move the instruments every frame (no physics)."));
    const QCommandLineOption eyeOption(QStringLiteral("eye-separation"), QCoreApplication::translate("microsim", "Stereo base in mm (default 24)."),
                                       QStringLiteral("MM"));
    const QCommandLineOption convOption(QStringLiteral("convergence"), QCoreApplication::translate("microsim", "Convergence distance in mm (default 200)."),
                                        QStringLiteral("MM"));
    for (const auto* opt : {&dbOption, &langOption, &sceneOption, &autopilotOption, &stereoOption, &sizeOption,
                            &screenshotOption, &framesOption, &fpsOption, &animateOption, &eyeOption, &convOption})
        parser.addOption(*opt);
    parser.process(app);
    db::installLogFile();

    if (parser.isSet(sceneOption)) {
        ViewingOptions o;
        o.autopilot = parser.value(autopilotOption);
        o.scene = parser.value(sceneOption);
        const auto mode = ui::stereoModeFromName(parser.value(stereoOption));
        const QRegularExpressionMatch size = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(sizeOption));
        bool framesOk = false;
        o.frames = parser.value(framesOption).toInt(&framesOk);
        if (!mode || !size.hasMatch() || !framesOk || o.frames < 1) {
            printErr(QApplication::translate("main", "Invalid --stereo, --size or --frames value."));
            return 2;
        }
        o.stereo = *mode;
        o.size = QSize(size.captured(1).toInt(), size.captured(2).toInt());
        o.screenshot = parser.value(screenshotOption);
        o.fpsReport = parser.isSet(fpsOption);
        o.animate = parser.isSet(animateOption);
        if (parser.isSet(eyeOption)) o.eyeSeparation_mm = parser.value(eyeOption).toDouble();
        if (parser.isSet(convOption)) o.convergence_mm = parser.value(convOption).toDouble();
        return o.autopilot.isEmpty() ? runViewingMode(o) : runSimulatedView(o);
    }

    const QString path = parser.isSet(dbOption) ? parser.value(dbOption) : db::Database::defaultPath();
    std::unique_ptr<db::Database> database;
    for (int attempt = 0; !database; ++attempt) {
        try {
            database = std::make_unique<db::Database>(path);
        } catch (const db::IntegrityError& e) {
            if (attempt > 0 || !ui::offerRestoreFromBackup(path, e.problems())) return 1;
        } catch (const db::DbError& e) {
            QMessageBox::critical(nullptr, QApplication::translate("main", "MicroSim"),
                                  QApplication::translate("main", "The database cannot be opened:\n%1").arg(e.message()));
            return 1;
        }
    }
    std::optional<db::User> user;
    {
        db::AccountRepository accounts(*database);
        if (accounts.userCount() == 0) {
            ui::SetupDialog setup(accounts);
            if (setup.exec() != QDialog::Accepted) return 0;
        }
        ui::LoginDialog login(accounts);
        if (login.exec() != QDialog::Accepted || !login.user()) return 0;
        user = *login.user();
    }
    // The window owns the database: a restore from its admin menu closes and re-opens it.
    ui::MainWindow window(std::move(database), *user);
    window.show();
    return QApplication::exec();
}
