#include <simcore/definition_error.h>
#include <simcore/scene_def.h>

#include <set>

namespace simcore {

namespace {

bool hasObject(const SceneDef& s, const std::string& name)
{
    if (findVessel(s, name) || findInstrument(s, name)) return true;
    return s.suture && s.suture->name == name;
}

}  // namespace

void validate(const SceneDef& scene)
{
    std::set<std::string> names;
    auto claim = [&](const std::string& name, const std::string& field) {
        if (name.empty()) throw DefinitionError(field, "an object needs a name");
        if (!names.insert(name).second) throw DefinitionError(field, "the name \"" + name + "\" is used twice");
    };
    for (std::size_t i = 0; i < scene.vessels.size(); ++i)
        claim(scene.vessels[i].name, "SceneDef.vessels[" + std::to_string(i) + "].name");
    if (scene.suture) {
        claim(scene.suture->name, "SceneDef.suture.name");
        validate(scene.suture->suture);
        if (!scene.suture->heldBy.empty()) {
            if (!findInstrument(scene, scene.suture->heldBy))
                throw DefinitionError("SceneDef.suture.heldBy", "no instrument named \"" + scene.suture->heldBy + "\"");
            if (!interacts(scene, scene.suture->heldBy, scene.suture->name))
                throw DefinitionError("SceneDef.suture.heldBy", "the interaction table must join the holder and the suture");
        }
        for (std::size_t i = 0; i < scene.suture->prePierced.size(); ++i) {
            const PrePierceDef& pp = scene.suture->prePierced[i];
            const std::string field = "SceneDef.suture.prePierced[" + std::to_string(i) + "].vessel";
            if (!findVessel(scene, pp.vessel)) throw DefinitionError(field, "no vessel named \"" + pp.vessel + "\"");
            if (!interacts(scene, scene.suture->name, pp.vessel))
                throw DefinitionError(field, "the interaction table must join the suture and the vessel");
        }
        const auto& path = scene.suture->path_mm;
        for (std::size_t i = 0; i < path.size(); ++i) {
            const std::string field = "SceneDef.suture.path_mm[" + std::to_string(i) + "]";
            if (!path[i].allFinite()) throw DefinitionError(field, "must be finite");
            const Vec3& before = i == 0 ? scene.suture->swage_mm : path[i - 1];
            if ((path[i] - before).norm() < 1e-9)
                throw DefinitionError(field, i == 0 ? "repeats the swage" : "repeats the point before it");
        }
    }
    bool handTaken[kInstrumentCount] = {false, false};
    for (std::size_t i = 0; i < scene.instruments.size(); ++i) {
        const auto& ins = scene.instruments[i];
        const std::string field = "SceneDef.instruments[" + std::to_string(i) + "]";
        claim(ins.name, field + ".name");
        const int h = static_cast<int>(ins.hand);
        if (handTaken[h])
            throw DefinitionError(field + ".hand", "the " + std::string(instrumentName(ins.hand)) + " hand already drives an instrument");
        handTaken[h] = true;
        validate(ins.tool);
    }
    std::set<std::pair<std::string, std::string>> rows;
    for (std::size_t i = 0; i < scene.interactions.size(); ++i) {
        const auto& r = scene.interactions[i];
        const std::string field = "SceneDef.interactions[" + std::to_string(i) + "]";
        if (!hasObject(scene, r.a)) throw DefinitionError(field + ".a", "no object named \"" + r.a + "\"");
        if (!hasObject(scene, r.b)) throw DefinitionError(field + ".b", "no object named \"" + r.b + "\"");
        if (r.a == r.b) throw DefinitionError(field, "an object cannot interact with itself here");
        if (findVessel(scene, r.a) && findVessel(scene, r.b))
            throw DefinitionError(field, "vessel-vessel contact is not simulated; remove the row");
        const auto key = r.a < r.b ? std::make_pair(r.a, r.b) : std::make_pair(r.b, r.a);
        if (!rows.insert(key).second) throw DefinitionError(field, "the pair is named twice");
    }
    if (scene.tissue.iterationsPerStep < 1)
        throw DefinitionError("SceneDef.tissue.iterationsPerStep", "must be at least 1");
    if (!(scene.tissue.sleepMotion_mm >= 0.0))
        throw DefinitionError("SceneDef.tissue.sleepMotion_mm", "must not be negative");
}

const VesselObjectDef* findVessel(const SceneDef& scene, const std::string& name)
{
    for (const auto& v : scene.vessels)
        if (v.name == name) return &v;
    return nullptr;
}

const InstrumentObjectDef* findInstrument(const SceneDef& scene, const std::string& name)
{
    for (const auto& i : scene.instruments)
        if (i.name == name) return &i;
    return nullptr;
}

bool interacts(const SceneDef& scene, const std::string& a, const std::string& b)
{
    for (const auto& r : scene.interactions)
        if ((r.a == a && r.b == b) || (r.a == b && r.b == a)) return true;
    return false;
}

}  // namespace simcore
