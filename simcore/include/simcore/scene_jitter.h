#pragma once
// Moves each vessel end off its nominal placement, reproducibly from a seed:
// how `run --jitter SEED` checks that an autopilot aims at the scene it sees
// rather than at the numbers in the scene file. The cut end is the pivot, so it
// moves by exactly the shift; the turn tilts the axis (a turn about the axis
// itself would not move a cylinder).
#include <simcore/scene_def.h>

#include <cstdint>
#include <string>
#include <vector>

namespace simcore {

struct JitterDef {
    double maxShift_mm = 0.2;  // the cut end's centre moves at most this far, mm
    double maxTurn_deg = 5.0;  // the axis turns at most this much, degrees
    // Along its own axis, out of the cut (into the anastomosis gap), an end moves
    // at most this far, so the two ends of a 0.2 mm gap never run into each
    // other (two ends 0.05 mm in, each rim tilted 5 deg: 0.19 mm), mm.
    double maxIntoGap_mm = 0.05;
};

struct VesselJitter {
    std::string vessel;
    Vec3 shift_mm = Vec3::Zero();  // of the cut end's centre
    Vec3 turnAxis = Vec3::UnitZ(); // unit, perpendicular to the nominal axis
    double turn_deg = 0.0;
};

// The same seed gives the same placement on every machine (no std:: distributions).
std::vector<VesselJitter> jitterScene(SceneDef& scene, std::uint64_t seed, const JitterDef& def = {});

}  // namespace simcore
