// `microsim-cli replay FILE [--json]`: re-runs a recording's consumed samples
// through the simulation and prints the same document as the recorded run.
#include "cli_command.h"
#include "run_session.h"

#include <simcore/definition_error.h>
#include <simcore/runtime/sample_feed.h>

#include <QJsonDocument>

namespace microsim::cli {
namespace {

int replay(const CliContext& ctx)
{
    QStringList args = ctx.args;
    const bool json = takeFlag(args, QStringLiteral("--json"));
    if (args.size() != 1 || args.first().startsWith(QLatin1String("--")))
        return usageError(QStringLiteral("usage: microsim-cli replay FILE [--json]"));
    const QString file = args.first();
    try {
        simcore::Recording rec;
        try {
            rec = simcore::readRecordingFile(file.toStdString());
        } catch (const std::exception& e) {
            return usageError(QStringLiteral("replay: %1: %2").arg(file, QString::fromUtf8(e.what())));
        }
        const auto& h = rec.header;
        std::optional<QString> lesson;
        if (!h.lessonId.empty()) lesson = QString::fromStdString(h.lessonId);
        RunTarget target = loadRunTarget(QString::fromStdString(h.sceneName), std::nullopt);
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
