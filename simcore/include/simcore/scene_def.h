#pragma once
// A scene: the objects a simulation holds. curriculum fills it from a scene
// file; simcore builds the simulation from it and nothing else.
#include <simcore/tissue/vessel_def.h>

#include <string>
#include <vector>

namespace simcore {

struct VesselObjectDef {
    std::string name;  // unique object name in the scene, e.g. "vessel_a"
    VesselDef vessel;
};

struct SceneDef {
    std::string name;                     // e.g. "vessel-handling"
    std::vector<VesselObjectDef> vessels;
};

}  // namespace simcore
