// `microsim-cli replay FILE [--json]` and `replay --db PATH --attempt ID [--json]`:
// re-runs a recording's consumed samples
// through the simulation and prints the same document as the recorded run.
#include "cli_command.h"
#include "attempt_store.h"
#include "run_session.h"

#include <db/database.h>
#include <db/errors.h>
#include <simcore/definition_error.h>
#include <simcore/runtime/sample_feed.h>

#include <QJsonDocument>

namespace microsim::cli {
namespace {

int replay(const CliContext& ctx)
{
    QStringList args = ctx.args;
    const bool json = takeFlag(args, QStringLiteral("--json"));
    bool missing = false;
    std::optional<QString> dbPath = takeOption(args, QStringLiteral("--db"), &missing);
    if (!dbPath) dbPath = ctx.dbPath;
    const std::optional<QString> attempt = takeOption(args, QStringLiteral("--attempt"), &missing);
    const bool fromFile = !attempt;
    if (missing || (fromFile && (args.size() != 1 || args.first().startsWith(QLatin1String("--")))) || (!fromFile && !args.isEmpty()))
        return usageError(QStringLiteral("usage: microsim-cli replay FILE [--json]\n       microsim-cli replay --db PATH --attempt ID [--json]"));
    bool idOk = true;
    const qint64 attemptId = attempt ? attempt->toLongLong(&idOk) : 0;
    if (!idOk || (attempt && attemptId <= 0)) return usageError(QStringLiteral("replay: --attempt must be a positive attempt id"));
    const QString file = fromFile ? args.first() : QStringLiteral("%1#attempt-%2").arg(dbPath.value_or(db::Database::defaultPath())).arg(attemptId);
    try {
        simcore::Recording rec;
        try {
            rec = fromFile ? simcore::readRecordingFile(file.toStdString())
                           : loadStoredRecording(dbPath.value_or(db::Database::defaultPath()), attemptId);
        } catch (const db::DbError& e) {
            return usageError(QStringLiteral("replay: %1").arg(e.message()));
        } catch (const std::exception& e) {
            return usageError(QStringLiteral("replay: %1: %2").arg(file, QString::fromUtf8(e.what())));
        }
        const auto& h = rec.header;
        std::optional<QString> lesson;
        if (!h.lessonId.empty()) lesson = QString::fromStdString(h.lessonId);
        RunTarget target = loadRunTarget(QString::fromStdString(h.sceneName), std::nullopt);
        if (h.jittered) applyJitter(target, h.jitterSeed);
        if (lesson) {
            const RunTarget withLesson = loadRunTarget(std::nullopt, lesson);
            if (withLesson.lesson->contentHash.toStdString() != h.lessonContentHash)
                printErr(QStringLiteral("replay: %1: lesson '%2' changed since the recording (content hash differs)").arg(file, *lesson));
            target.lesson = withLesson.lesson;
        }
        if (target.scene.contentHash.toStdString() != h.sceneContentHash)
            return usageError(QStringLiteral("replay: %1: scene '%2' changed since the recording (content hash %3, recorded %4); "
                                             "the replay would not reproduce the attempt")
                                  .arg(file, QString::fromStdString(h.sceneName), QString::fromLatin1(target.scene.contentHash),
                                       QString::fromStdString(h.sceneContentHash)));
        std::uint64_t steps = rec.totalSteps;
        if (!rec.finished) {
            steps = rec.steps.empty() ? 0 : rec.steps.back().step + 1;
            printErr(QStringLiteral("replay: %1: the recording has no end record (interrupted); replaying its %2 steps").arg(file).arg(steps));
        }
        if (steps == 0) return usageError(QStringLiteral("replay: %1: the recording holds no steps").arg(file));
        simcore::ReplayFeed feed(rec);
        simcore::SimulationOptions options;
        options.loop.dt_s = h.dt_s;
        options.loop.duration_s = double(steps) * h.dt_s;
        const RunOutcome out = runSimulation(target, options, feed, nullptr);
        if (json) printOut(QString::fromUtf8(QJsonDocument(out.report).toJson(QJsonDocument::Indented)));
        else printOut(QStringLiteral("%1 steps replayed, state %2").arg(out.stats.steps).arg(QString::fromStdString(out.stateHash)));
        if (rec.finished && !rec.finalStateHash.empty() && rec.finalStateHash != out.stateHash) {
            printErr(QStringLiteral("replay: %1: the replay ended in state %2, the recording in %3: this program does not reproduce it")
                         .arg(file, QString::fromStdString(out.stateHash), QString::fromStdString(rec.finalStateHash)));
            return 1;
        }
        return 0;
    } catch (const curriculum::LoadError& e) {
        return usageError(QStringLiteral("replay: %1").arg(e.message()));
    } catch (const simcore::DefinitionError& e) {
        return usageError(QStringLiteral("replay: %1").arg(QString::fromUtf8(e.what())));
    } catch (const std::exception& e) {
        printErr(QStringLiteral("replay: %1").arg(QString::fromUtf8(e.what())));
        return 1;
    }
}

const CliRegistration reg{{"replay", "re-run a recording and print the recorded run's document", &replay}};

}  // namespace
}  // namespace microsim::cli
