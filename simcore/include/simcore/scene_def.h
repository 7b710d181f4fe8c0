#pragma once
// A scene: the objects a simulation holds and the table of what acts on what.
// curriculum fills it from a scene file; simcore builds the simulation from it
// and nothing else. A scene without a suture runs no suture stage, one whose
// interaction table names no collision pair runs no collision stage.
#include <simcore/math/vec.h>
#include <simcore/suture/suture_def.h>
#include <simcore/tissue/vessel_def.h>
#include <simcore/tools/tool_def.h>
#include <simcore/tracker/tracker_sample.h>

#include <optional>
#include <string>
#include <vector>

namespace simcore {

struct VesselObjectDef {
    std::string name;  // unique object name in the scene, e.g. "vessel_a"
    VesselDef vessel;
};

// A place where the thread already passes through a vessel wall at the start
// (a stitch passed before the exercise begins, e.g. the knot-tying stage). The
// suture stage pierces the thread there at reset: the face of the vessel's
// settled surface nearest point_mm, at the arc position of the straight thread
// nearest to it. The thread's layout must pass within a few hundredths of a mm.
struct PrePierceDef {
    std::string vessel;             // name of a vessel the thread interacts with
    Vec3 point_mm = Vec3::Zero();   // on or near the vessel's surface, scene frame, mm
};

// The needle and thread, laid out straight at the start (Suture's constructor).
struct SutureObjectDef {
    std::string name = "suture";
    SutureDef suture;
    Vec3 swage_mm{0.0, 3.0, 1.0};       // needle swage at the start, mm
    Vec3 direction{0.0, 1.0, 0.0};      // unit: the thread trails from the swage this way
    Vec3 needleSide{1.0, 0.0, 0.0};     // the needle's arc lies towards this side of the thread
    // Name of the instrument whose closed jaws hold the needle at the start (the
    // needle is handed over loaded, as a scrub nurse does); empty: the needle is free.
    std::string heldBy;
    // Walls the thread already passes through at the start, in any order.
    std::vector<PrePierceDef> prePierced;
    // Where the thread lies at the start, after the swage: a polyline, mm
    // (empty: straight along direction). A stitch already made runs under the
    // surface between its holes, as a needle leaves it; a thread laid straight
    // over them would let a throw slide off across the stitch.
    std::vector<Vec3> path_mm;
};

// An instrument a tracker hand drives.
struct InstrumentObjectDef {
    std::string name;                    // e.g. "forceps_left"
    Instrument hand = Instrument::Left;  // the tracker channel that drives it
    ToolDef tool;
    Pose restPose;                       // where it is drawn before its tracker reports, scene frame
};

// One row of the interaction table.
//   vessel  x instrument: grasp and poke
//   suture  x instrument: grasp of the needle (needle holder) or the thread
//   suture  x vessel:     needle piercing (swept needle tip against the surface)
//                         and the thread resting on / through the surface
//   instrument x instrument: contact reported as an event
struct InteractionRowDef {
    std::string a, b;  // object names, a != b, order free
};

struct TissueSolverDef {
    std::string solver = "newton-pcg";  // makeQuasiStaticSolver name
    int iterationsPerStep = 1;          // work units per 1 ms step (Newton iterations or sweeps)
    // A vessel no tool, thread or poke acts on is solved only until its largest
    // node motion in a step falls below this; then it sleeps until touched, mm.
    double sleepMotion_mm = 1e-6;
};

struct SceneDef {
    std::string name;                     // e.g. "vessel-handling"
    std::vector<VesselObjectDef> vessels;
    std::optional<SutureObjectDef> suture;
    std::vector<InstrumentObjectDef> instruments;
    std::vector<InteractionRowDef> interactions;
    TissueSolverDef tissue;
    Vec3 gravity_mm_per_s2{0.0, 0.0, -9810.0};
    double floorZ_mm = -1.0;              // the mat under the vessels; the thread rests on it, mm
};

// Throws DefinitionError naming the field: duplicate or empty names, interaction
// rows naming unknown objects or an object twice, two instruments on one hand.
void validate(const SceneDef& scene);

// The object named, or null.
const VesselObjectDef* findVessel(const SceneDef& scene, const std::string& name);
const InstrumentObjectDef* findInstrument(const SceneDef& scene, const std::string& name);
// True when the table has a row joining a and b (either order).
bool interacts(const SceneDef& scene, const std::string& a, const std::string& b);

}  // namespace simcore
