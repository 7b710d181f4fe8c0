#pragma once
// The events of a run as the outside sees them: simulated time, a stable type
// name, and named fields. Stages and the loop produce them in step order; the
// command line prints them, db stores them, metrics are computed from them.
#include <simcore/math/vec.h>

#include <string>
#include <variant>
#include <vector>

namespace simcore {

struct EventField {
    std::string key;
    std::variant<double, std::string, Vec3> value;  // numbers in the unit the key names (…_mm, …_deg, …_n)
};

struct SimEvent {
    double t = 0.0;      // simulated time, s
    std::string type;    // "grasp", "release", "needle_entry", … (README lists them)
    std::vector<EventField> fields;

    SimEvent& with(std::string key, double v) { fields.push_back({std::move(key), v}); return *this; }
    SimEvent& with(std::string key, std::string v) { fields.push_back({std::move(key), std::move(v)}); return *this; }
    SimEvent& with(std::string key, const Vec3& v) { fields.push_back({std::move(key), v}); return *this; }
    const EventField* field(const std::string& key) const
    {
        for (const auto& f : fields)
            if (f.key == key) return &f;
        return nullptr;
    }
    double number(const std::string& key, double fallback = 0.0) const
    {
        const EventField* f = field(key);
        return f && std::holds_alternative<double>(f->value) ? std::get<double>(f->value) : fallback;
    }
    std::string text(const std::string& key) const
    {
        const EventField* f = field(key);
        return f && std::holds_alternative<std::string>(f->value) ? std::get<std::string>(f->value) : std::string();
    }
    Vec3 vector(const std::string& key) const
    {
        const EventField* f = field(key);
        return f && std::holds_alternative<Vec3>(f->value) ? std::get<Vec3>(f->value) : Vec3(Vec3::Zero());
    }
};

}  // namespace simcore
