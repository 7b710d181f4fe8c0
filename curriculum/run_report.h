#pragma once
// The JSON document of a run (`microsim-cli run|replay --json`, stored with an
// attempt): metrics, events, state hash, steps, validity. Keys are a contract,
// listed in the README.
#include <simcore/runtime/simulation.h>

#include <QJsonObject>

namespace curriculum {

QJsonObject eventJson(const simcore::SimEvent& e);
QJsonObject metricsJson(const std::vector<simcore::MetricValue>& metrics);
// metrics, events, state_hash, steps, valid, invalid_reasons, time_s, stages.
QJsonObject runReport(const simcore::Simulation& sim, const simcore::LoopStats& stats);
// `--dump-state`: objects maps each object's name to its nodes as [x, y, z] in mm.
QJsonObject stateDump(const simcore::Simulation& sim, const simcore::LoopStats& stats);

}  // namespace curriculum
