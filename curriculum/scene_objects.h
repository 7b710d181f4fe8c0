#pragma once
// The object types of a scene file ("vessel", "suture", "instrument") read into
// simcore definitions; every field and its unit is listed in the README.
#include "json_reader.h"

#include <simcore/scene_def.h>

namespace curriculum {

simcore::Vec3 readVec3(const JsonReader& r, const QString& key, const simcore::Vec3& fallback);
simcore::VesselDef readVessel(const JsonReader& o);
// A flat practice membrane (one side of its slit): VesselDef with shape Sheet.
simcore::VesselDef readMembrane(const JsonReader& o);
simcore::SutureObjectDef readSuture(const JsonReader& o, const std::string& name);
simcore::InstrumentObjectDef readInstrument(const JsonReader& o, const std::string& name);
simcore::TissueSolverDef readTissueSolver(const JsonReader& o);

}  // namespace curriculum
