#pragma once
// What the simulation's stages hand each other at a step boundary. Each stage
// writes its own output during a step; the others read the previous step's.
#include <simcore/collision/collision_world.h>
#include <simcore/runtime/sim_event.h>
#include <simcore/suture/suture.h>
#include <simcore/tissue/mass_spring.h>

#include <vector>

namespace simcore {

struct TissueOutput {
    std::vector<std::vector<Vec3>> positions;  // per vessel, mm
    std::vector<std::vector<std::uint8_t>> held; // per vessel node: 1 while a tool holds it
    std::vector<SimEvent> events;               // this step's
    double maxStrain = 0.0;                      // largest link engineering strain of this step, all vessels
    std::vector<std::uint8_t> awake;             // per vessel: 1 when it was solved this step
};

// The thread as a polyline: one entry per piece, from the needle tip (piece 0)
// or the cut end to the tail.
struct SutureOutput {
    std::vector<std::vector<Vec3>> pieces;      // mm
    int needleEdges = 0;                         // rigid edges at the start of piece 0
    bool needlePresent = false;
    NeedlePose needlePose;                       // valid when needlePresent
    std::vector<TissueForce> tissueForces;       // surface index = vessel index
    std::vector<SimEvent> events;
    // Which hand holds what: 0 nothing, 1 the needle, 2 the thread.
    int holding[2] = {0, 0};
    int activePierces = 0;                       // pierce constraints holding the thread or needle in tissue
};

// A crossing of a vessel surface by the needle tip edge over one step.
struct NeedleCrossing {
    int vessel = -1;
    std::int32_t triangle = -1;
    Vec3 point = Vec3::Zero();        // mm
    Vec3 barycentric = Vec3::Zero();
    Vec3 normal = Vec3::Zero();       // unit outward normal of the face at the crossing
    Vec3 direction = Vec3::Zero();    // unit direction the needle tip travels along the needle
    bool entering = false;            // into the wall's material
    double toi = 1.0;                 // fraction of the step
};

struct CollisionOutput {
    std::vector<NeedleCrossing> crossings;  // this step's, in time order
    int instrumentContacts = 0;             // instrument-instrument contacts this step
    std::size_t contacts = 0;               // all contacts of the step
    std::uint64_t contactHash = 0;
    std::vector<SimEvent> events;
};

}  // namespace simcore
