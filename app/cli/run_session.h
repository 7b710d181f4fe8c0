#pragma once
// What `run` and `replay` share: the scene or lesson a run is about, and one
// simulation run from a sample feed to its JSON report.
#include <curriculum/lesson.h>
#include <curriculum/scene_loader.h>
#include <simcore/runtime/recording.h>
#include <simcore/runtime/simulation.h>
#include <simcore/scene_jitter.h>

#include <QHash>
#include <QJsonObject>

#include <functional>
#include <optional>

namespace microsim::cli {

struct RunTarget {
    curriculum::LoadedScene scene;
    std::optional<curriculum::Lesson> lesson;
    std::optional<std::uint64_t> jitterSeed;    // --jitter: the vessels were moved off their placement
    std::vector<simcore::VesselJitter> jitter;  // what the seed did, per vessel
};

// --scene NAME|FILE or --lesson ID. Throws curriculum::LoadError.
RunTarget loadRunTarget(const std::optional<QString>& scene, const std::optional<QString>& lesson);

// Moves the target's vessels by jitterScene(seed) and remembers it.
void applyJitter(RunTarget& target, std::uint64_t seed);

simcore::RecordingHeader recordingHeader(const RunTarget& target, double dt_s, unsigned threads);

struct RunOutcome {
    QJsonObject report;
    QJsonObject state;
    std::string stateHash;
    simcore::LoopStats stats;
    QHash<QString, QString> metricUnits;  // metric name -> unit
};

// Builds the simulation and runs it to the end. Throws simcore::DefinitionError
// for a scene simcore refuses.
RunOutcome runSimulation(const RunTarget& target, const simcore::SimulationOptions& options, simcore::SampleFeed& feed,
                         simcore::RecordingWriter* recorder, const simcore::Simulation::EventSink& events = {},
                         const std::function<void(simcore::Simulation&)>& beforeRun = {});

// Writes a JSON document to a file; false with *error set when it cannot.
bool writeJsonFile(const QString& path, const QJsonObject& doc, QString* error);

}  // namespace microsim::cli
