#include <simcore/tracker/script_def.h>

#include <simcore/definition_error.h>

#include <algorithm>
#include <string>

namespace simcore {

void validate(const ScriptDef& def)
{
    if (!(def.sampleRate_hz > 0.0 && def.sampleRate_hz <= 10000.0))
        throw DefinitionError("ScriptDef.sampleRate_hz", "must be in (0, 10000], got " + std::to_string(def.sampleRate_hz));
    if (def.instruments.empty()) throw DefinitionError("ScriptDef.instruments", "must name at least one instrument");
    for (std::size_t i = 0; i < def.instruments.size(); ++i) {
        const auto& s = def.instruments[i];
        const std::string field = "ScriptDef.instruments[" + std::to_string(i) + "]";
        for (std::size_t j = 0; j < i; ++j)
            if (def.instruments[j].instrument == s.instrument)
                throw DefinitionError(field + ".instrument", "is scripted twice");
        if (s.keyframes.empty()) throw DefinitionError(field + ".keyframes", "must not be empty");
        for (std::size_t k = 0; k < s.keyframes.size(); ++k) {
            const Keyframe& f = s.keyframes[k];
            const std::string kf = field + ".keyframes[" + std::to_string(k) + "]";
            if (f.time_s < 0.0) throw DefinitionError(kf + ".time_s", "must not be negative");
            if (k > 0 && !(f.time_s > s.keyframes[k - 1].time_s))
                throw DefinitionError(kf + ".time_s", "must be later than the previous keyframe");
            if (!(f.jaw >= 0.0 && f.jaw <= 1.0)) throw DefinitionError(kf + ".jaw", "must be in [0, 1]");
            if (std::abs(f.pose.orientation.norm() - 1.0) > 1e-6)
                throw DefinitionError(kf + ".orientation", "must be a unit quaternion");
        }
    }
}

namespace {

Vec3 catmullRom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t0, double t1, double t2,
                double t3, double t)
{
    // Non-uniform Catmull-Rom (tangents from neighbouring keyframes over their time
    // spans), evaluated as a cubic Hermite segment between p1 and p2.
    const double h = t2 - t1;
    const Vec3 m1 = (t2 - t0) > 0 ? Vec3((p2 - p0) / (t2 - t0) * h) : Vec3(p2 - p1);
    const Vec3 m2 = (t3 - t1) > 0 ? Vec3((p3 - p1) / (t3 - t1) * h) : Vec3(p2 - p1);
    const double u = (t - t1) / h, u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p1 + (u3 - 2 * u2 + u) * m1 + (-2 * u3 + 3 * u2) * p2 + (u3 - u2) * m2;
}

}  // namespace

TrackerSample evaluate(const InstrumentScript& script, ScriptDef::Interpolation interp, double t)
{
    const auto& k = script.keyframes;
    TrackerSample s;
    s.time_s = t;
    s.instrument = script.instrument;
    if (t <= k.front().time_s || k.size() == 1) {
        const Keyframe& f = t <= k.front().time_s ? k.front() : k.back();
        s.pose = f.pose;
        s.jaw = f.jaw;
        return s;
    }
    if (t >= k.back().time_s) {
        s.pose = k.back().pose;
        s.jaw = k.back().jaw;
        return s;
    }
    const auto it = std::upper_bound(k.begin(), k.end(), t, [](double v, const Keyframe& f) { return v < f.time_s; });
    const std::size_t i2 = static_cast<std::size_t>(it - k.begin());
    const std::size_t i1 = i2 - 1;
    const Keyframe& a = k[i1];
    const Keyframe& b = k[i2];
    const double u = (t - a.time_s) / (b.time_s - a.time_s);
    if (interp == ScriptDef::Interpolation::CatmullRom) {
        const Keyframe& a0 = i1 > 0 ? k[i1 - 1] : a;
        const Keyframe& b1 = i2 + 1 < k.size() ? k[i2 + 1] : b;
        s.pose.position_mm = catmullRom(a0.pose.position_mm, a.pose.position_mm, b.pose.position_mm, b1.pose.position_mm,
                                        a0.time_s, a.time_s, b.time_s, b1.time_s, t);
    } else {
        s.pose.position_mm = a.pose.position_mm + u * (b.pose.position_mm - a.pose.position_mm);
    }
    s.pose.orientation = a.pose.orientation.slerp(u, b.pose.orientation).normalized();
    s.jaw = a.jaw + u * (b.jaw - a.jaw);
    return s;
}

double scriptEnd_s(const ScriptDef& def)
{
    double e = 0;
    for (const auto& s : def.instruments)
        if (!s.keyframes.empty()) e = std::max(e, s.keyframes.back().time_s);
    return e;
}

}  // namespace simcore
