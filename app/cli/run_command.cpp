// `microsim-cli run (--scene NAME|FILE | --lesson ID)
//                   [--autopilot NAME | --script FILE | --igtl HOST:PORT [--igtl-map DEVICE=left|right]...]
//                   [--seconds S] [--realtime] [--threads N] [--record FILE] [--dump-state FILE] [--json]
//                   [--jitter SEED] [--db PATH] [--user NAME]`
// Runs a scene headless and prints the run's JSON document (README, "run").
#include "cli_command.h"
#include "attempt_store.h"
#include "run_session.h"

#include <curriculum/autopilot_loader.h>
#include <curriculum/script_loader.h>
#include <db/database.h>
#include <db/errors.h>
#include <simcore/definition_error.h>
#include <simcore/runtime/sample_feed.h>
#include <simcore/tracker/igtl_source.h>
#include <simcore/tracker/scripted_source.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <memory>

namespace microsim::cli {
namespace {

constexpr const char* kUsage =
    "usage: microsim-cli run (--scene NAME|FILE | --lesson ID)\n"
    "         [--autopilot NAME | --script FILE | --igtl HOST:PORT [--igtl-map DEVICE=left|right]...]\n"
    "         [--seconds S] [--realtime] [--threads N] [--record FILE] [--dump-state FILE] [--json]\n"
    "         [--jitter SEED] [--db PATH] [--user NAME]";

struct RunArgs {
    std::optional<QString> scene, lesson, autopilot, script, igtl, record, dumpState, db, user;
    QStringList igtlMaps;
    double seconds = 0.0;
    bool realtime = false, json = false;
    int threads = 1;
    std::optional<std::uint64_t> jitter;
};

// Returns an error message, empty when the arguments are usable.
QString parse(QStringList args, RunArgs& r, const std::optional<QString>& globalDb)
{
    bool missing = false;
    auto opt = [&](const char* name) {
        auto v = takeOption(args, QString::fromLatin1(name), &missing);
        return v;
    };
    r.scene = opt("--scene");
    r.lesson = opt("--lesson");
    r.autopilot = opt("--autopilot");
    r.script = opt("--script");
    r.igtl = opt("--igtl");
    r.record = opt("--record");
    r.dumpState = opt("--dump-state");
    r.db = opt("--db");
    if (!r.db) r.db = globalDb;
    r.user = opt("--user");
    const auto seconds = opt("--seconds");
    const auto threads = opt("--threads");
    const auto jitter = opt("--jitter");
    for (;;) {
        const auto m = opt("--igtl-map");
        if (!m) break;
        r.igtlMaps << *m;
    }
    r.realtime = takeFlag(args, QStringLiteral("--realtime"));
    r.json = takeFlag(args, QStringLiteral("--json"));
    if (missing) return QStringLiteral("an option is missing its value");
    if (!args.isEmpty()) return QStringLiteral("unknown argument '%1'").arg(args.first());
    if (bool(r.scene) == bool(r.lesson)) return QStringLiteral("give exactly one of --scene and --lesson");
    if (int(bool(r.autopilot)) + int(bool(r.script)) + int(bool(r.igtl)) > 1)
        return QStringLiteral("give at most one of --autopilot, --script and --igtl");
    if (!r.igtlMaps.isEmpty() && !r.igtl) return QStringLiteral("--igtl-map needs --igtl");
    if (seconds) {
        bool ok = false;
        r.seconds = seconds->toDouble(&ok);
        if (!ok || !(r.seconds > 0) || r.seconds > 24 * 3600) return QStringLiteral("--seconds must be a positive number of seconds");
    }
    if (threads) {
        bool ok = false;
        r.threads = threads->toInt(&ok);
        if (!ok || r.threads < 1 || r.threads > 64) return QStringLiteral("--threads must be an integer from 1 to 64");
    }
    if (jitter) {
        bool ok = false;
        const qulonglong seed = jitter->toULongLong(&ok);
        if (!ok) return QStringLiteral("--jitter must be a non-negative integer seed, got '%1'").arg(*jitter);
        r.jitter = seed;
    }
    if (r.igtl && !(r.seconds > 0)) return QStringLiteral("an OpenIGTLink run needs --seconds (it has no end of its own)");
    if (!r.autopilot && !r.script && !r.igtl && !(r.seconds > 0))
        return QStringLiteral("without --autopilot, --script or --igtl a run needs --seconds");
    return {};
}

std::unique_ptr<simcore::TrackerSource> makeIgtl(const RunArgs& r, QString* error)
{
    simcore::IgtlSourceDef def;
    const QString hp = *r.igtl;
    const int colon = hp.lastIndexOf(QLatin1Char(':'));
    bool ok = false;
    const int port = colon > 0 ? hp.mid(colon + 1).toInt(&ok) : 0;
    if (!ok || port <= 0 || port > 65535) {
        *error = QStringLiteral("--igtl: expected HOST:PORT, got '%1'").arg(hp);
        return nullptr;
    }
    def.host = hp.left(colon).toStdString();
    def.port = port;
    for (const QString& m : r.igtlMaps) def.devices.push_back(simcore::parseIgtlMapping(m.toStdString()));
    return std::make_unique<simcore::IgtlSource>(def);
}

int run(const CliContext& ctx)
{
    RunArgs r;
    if (const QString err = parse(ctx.args, r, ctx.dbPath); !err.isEmpty()) return usageError(QStringLiteral("run: %1\n%2").arg(err, QLatin1String(kUsage)));
    try {
        RunTarget target = loadRunTarget(r.scene, r.lesson);
        if (r.jitter) applyJitter(target, *r.jitter);
        std::vector<std::unique_ptr<simcore::TrackerSource>> sources;
        if (r.script) {
            sources.push_back(std::make_unique<simcore::ScriptedSource>(curriculum::loadScript(*r.script).def));
        } else if (r.igtl) {
            QString err;
            auto s = makeIgtl(r, &err);
            if (!s) return usageError(QStringLiteral("run: %1").arg(err));
            sources.push_back(std::move(s));
        }
        curriculum::LoadedAutopilot pilot;
        std::unique_ptr<simcore::AutopilotFeed> pilotFeed;
        if (r.autopilot) {
            pilot = curriculum::loadAutopilot(*r.autopilot);
            pilotFeed = std::make_unique<simcore::AutopilotFeed>(*pilot.pilot);
        }
        std::vector<simcore::TrackerSource*> raw;
        for (auto& s : sources) raw.push_back(s.get());
        simcore::SourceFeed sourceFeed(raw);
        simcore::SampleFeed& feed = pilotFeed ? static_cast<simcore::SampleFeed&>(*pilotFeed) : sourceFeed;

        simcore::SimulationOptions options;
        options.loop.realtime = r.realtime || bool(r.igtl);
        options.loop.duration_s = r.seconds;
        options.mode = r.threads > 1 ? simcore::StageMode::Threaded : simcore::StageMode::Lockstep;

        std::unique_ptr<simcore::FileSink> sink;
        if (r.record) {
            try {
                sink = std::make_unique<simcore::FileSink>(r.record->toStdString());
            } catch (const std::exception& e) {
                return usageError(QStringLiteral("run: --record %1: %2").arg(*r.record, QString::fromUtf8(e.what())));
            }
        }
        // Only --user records an attempt: a run without it touches no database.
        std::unique_ptr<AttemptStore> attempt;
        if (r.user) {
            const QString path = r.db ? *r.db : db::Database::defaultPath();
            try {
                attempt = std::make_unique<AttemptStore>(path, *r.user, target);
            } catch (const db::DbError& e) {
                return usageError(QStringLiteral("run: %1").arg(e.message()));
            } catch (const std::runtime_error& e) {
                return usageError(QStringLiteral("run: %1").arg(QString::fromUtf8(e.what())));
            }
        }
        TeeSink tee(sink.get(), attempt ? &attempt->chunks() : nullptr);
        std::unique_ptr<simcore::RecordingWriter> writer;
        if (sink || attempt)
            writer = std::make_unique<simcore::RecordingWriter>(tee, recordingHeader(target, options.loop.dt_s, unsigned(r.threads)));
        RunOutcome out = runSimulation(target, options, feed, writer.get(),
                                             attempt ? attempt->eventSink() : simcore::Simulation::EventSink{},
                                             [&](simcore::Simulation& sim) {
                                                 if (pilotFeed) pilotFeed->attach(sim);
                                             });
        if (attempt) {
            attempt->finish(out);
            out.report.insert(QStringLiteral("attempt_id"), attempt->attemptId());
        }
        if (r.dumpState) {
            QString err;
            if (!writeJsonFile(*r.dumpState, out.state, &err)) {
                printErr(QStringLiteral("run: --dump-state %1").arg(err));
                return 1;
            }
        }
        if (r.json) {
            printOut(QString::fromUtf8(QJsonDocument(out.report).toJson(QJsonDocument::Indented)));
        } else {
            printOut(QStringLiteral("%1 steps, %2 s simulated, %3 events, state %4%5")
                         .arg(out.stats.steps)
                         .arg(out.stats.time_s)
                         .arg(out.report.value(QStringLiteral("events")).toArray().size())
                         .arg(QString::fromStdString(out.stateHash),
                              out.report.value(QStringLiteral("valid")).toBool() ? QString() : QStringLiteral(" (not valid for assessment)")));
        }
        return 0;
    } catch (const curriculum::LoadError& e) {
        return usageError(QStringLiteral("run: %1").arg(e.message()));
    } catch (const db::DbError& e) {
        printErr(QStringLiteral("run: %1").arg(e.message()));
        return 1;
    } catch (const simcore::DefinitionError& e) {
        return usageError(QStringLiteral("run: %1").arg(QString::fromUtf8(e.what())));
    } catch (const std::exception& e) {
        printErr(QStringLiteral("run: %1").arg(QString::fromUtf8(e.what())));
        return 1;
    }
}

const CliRegistration reg{{"run", "run a scene or lesson headless from a script, an autopilot or OpenIGTLink", &run}};

}  // namespace
}  // namespace microsim::cli
