#include "run_session.h"

#include <curriculum/run_report.h>
#include <simcore/version.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace microsim::cli {

RunTarget loadRunTarget(const std::optional<QString>& scene, const std::optional<QString>& lesson)
{
    RunTarget t;
    if (lesson) {
        t.lesson = curriculum::loadLesson(*lesson);
        t.scene = curriculum::loadScene(t.lesson->sceneName);
    } else {
        t.scene = curriculum::loadScene(*scene);
    }
    return t;
}

void applyJitter(RunTarget& target, std::uint64_t seed)
{
    target.jitterSeed = seed;
    target.jitter = simcore::jitterScene(target.scene.def, seed);
}

simcore::RecordingHeader recordingHeader(const RunTarget& target, double dt_s, unsigned threads)
{
    simcore::RecordingHeader h;
    h.programVersion = std::string(simcore::version());
    // A built-in scene is recorded by name, a file by its path: replay loads it the same way.
    h.sceneName = target.scene.source.startsWith(QLatin1String(":/")) ? target.scene.def.name
                                                                        : target.scene.source.toStdString();
    h.sceneContentHash = target.scene.contentHash.toStdString();
    if (target.lesson) {
        h.lessonId = target.lesson->id.toStdString();
        h.lessonVersion = std::to_string(target.lesson->version);
        h.lessonContentHash = target.lesson->contentHash.toStdString();
    }
    h.jittered = target.jitterSeed.has_value();
    h.jitterSeed = target.jitterSeed.value_or(0);
    h.dt_s = dt_s;
    h.threads = threads;
    return h;
}

RunOutcome runSimulation(const RunTarget& target, const simcore::SimulationOptions& options, simcore::SampleFeed& feed,
                         simcore::RecordingWriter* recorder, const simcore::Simulation::EventSink& events,
                         const std::function<void(simcore::Simulation&)>& beforeRun)
{
    simcore::Simulation sim(target.scene.def, options, feed, recorder);
    if (events) sim.setEventSink(events);
    if (beforeRun) beforeRun(sim);
    RunOutcome out;
    out.stats = sim.run();
    out.report = curriculum::runReport(sim, out.stats);
    QJsonObject sceneInfo{{"name", QString::fromStdString(target.scene.def.name)},
                          {"content_hash", QString::fromLatin1(target.scene.contentHash)}};
    out.report.insert(QStringLiteral("scene"), sceneInfo);
    if (target.lesson)
        out.report.insert(QStringLiteral("lesson"), QJsonObject{{"id", target.lesson->id},
                                                                {"version", target.lesson->version},
                                                                {"content_hash", QString::fromLatin1(target.lesson->contentHash)}});
    if (target.jitterSeed) {
        QJsonArray vessels;
        auto vec = [](const simcore::Vec3& v) { return QJsonObject{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; };
        for (const simcore::VesselJitter& j : target.jitter) {
            QJsonObject o{{"object", QString::fromStdString(j.vessel)}, {"shift_mm", vec(j.shift_mm)}, {"turn_deg", j.turn_deg}};
            // Where the end now lies, so a script can check a placement without redoing the jitter.
            if (const simcore::VesselObjectDef* v = simcore::findVessel(target.scene.def, j.vessel)) {
                const simcore::Vec3 axis = v->vessel.axis.normalized();
                o.insert(QStringLiteral("axis"), vec(axis));
                o.insert(QStringLiteral("cut_end_mm"), vec(v->vessel.origin + axis * v->vessel.length_mm));
            }
            vessels.append(o);
        }
        // A string: a 64-bit seed does not survive a JSON number (a double).
        out.report.insert(QStringLiteral("jitter"), QJsonObject{{"seed", QString::number(*target.jitterSeed)}, {"vessels", vessels}});
    }
    out.state = curriculum::stateDump(sim, out.stats);
    out.stateHash = sim.stateHash();
    for (const simcore::MetricValue& m : sim.metrics())
        out.metricUnits.insert(QString::fromStdString(m.name), QString::fromStdString(m.unit));
    return out;
}

bool writeJsonFile(const QString& path, const QJsonObject& doc, QString* error)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    f.write(QJsonDocument(doc).toJson(QJsonDocument::Compact));
    if (!f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

}  // namespace microsim::cli
