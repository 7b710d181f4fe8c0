#include "run_report.h"

#include <QJsonArray>

namespace curriculum {

namespace {

QJsonArray vec3Json(const simcore::Vec3& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

}  // namespace

QJsonObject eventJson(const simcore::SimEvent& e)
{
    QJsonObject o{{"t", e.t}, {"type", QString::fromStdString(e.type)}};
    for (const simcore::EventField& f : e.fields) {
        const QString key = QString::fromStdString(f.key);
        if (const double* d = std::get_if<double>(&f.value)) o.insert(key, *d);
        else if (const std::string* s = std::get_if<std::string>(&f.value)) o.insert(key, QString::fromStdString(*s));
        else o.insert(key, vec3Json(std::get<simcore::Vec3>(f.value)));
    }
    return o;
}

QJsonObject metricsJson(const std::vector<simcore::MetricValue>& metrics)
{
    QJsonObject o;
    for (const simcore::MetricValue& m : metrics) {
        const QString key = QString::fromStdString(m.name);
        if (const double* d = std::get_if<double>(&m.value)) {
            o.insert(key, *d);
        } else if (const std::int64_t* i = std::get_if<std::int64_t>(&m.value)) {
            o.insert(key, static_cast<qint64>(*i));
        } else if (const auto* a = std::get_if<std::vector<double>>(&m.value)) {
            QJsonArray arr;
            for (double v : *a) arr.append(v);
            o.insert(key, arr);
        } else {
            QJsonArray arr;
            for (const std::string& s : std::get<std::vector<std::string>>(m.value)) arr.append(QString::fromStdString(s));
            o.insert(key, arr);
        }
    }
    return o;
}

QJsonObject runReport(const simcore::Simulation& sim, const simcore::LoopStats& stats)
{
    QJsonArray events;
    for (const simcore::SimEvent& e : sim.events()) events.append(eventJson(e));
    QJsonArray reasons, stages;
    for (const std::string& r : sim.invalidReasons()) reasons.append(QString::fromStdString(r));
    for (const std::string& s : sim.stageNames()) stages.append(QString::fromStdString(s));
    return QJsonObject{{"metrics", metricsJson(sim.metrics())},
                       {"events", events},
                       {"state_hash", QString::fromStdString(sim.stateHash())},
                       {"steps", static_cast<qint64>(stats.steps)},
                       {"time_s", stats.time_s},
                       {"valid", sim.valid()},
                       {"invalid_reasons", reasons},
                       {"stages", stages}};
}

QJsonObject stateDump(const simcore::Simulation& sim, const simcore::LoopStats& stats)
{
    QJsonObject objects;
    for (const simcore::ObjectNodes& o : sim.objectNodes()) {
        QJsonArray nodes;
        for (const simcore::Vec3& p : o.positions) nodes.append(vec3Json(p));
        objects.insert(QString::fromStdString(o.name), nodes);
    }
    return QJsonObject{{"format_version", 1},
                       {"scene", QString::fromStdString(sim.scene().name)},
                       {"time_s", stats.time_s},
                       {"steps", static_cast<qint64>(stats.steps)},
                       {"gravity_mm_per_s2", vec3Json(sim.scene().gravity_mm_per_s2)},
                       {"objects", objects}};
}

}  // namespace curriculum
