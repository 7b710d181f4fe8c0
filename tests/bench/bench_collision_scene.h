#pragma once
// The collision benchmark's stand-in for the end-to-end-1mm scene (not in the
// tree yet), built from the same parts the scene will use: two 1 mm artery ends
// from simcore::vesselPreset / buildVessel along x with their cut ends 0.1 mm
// either side of x = 0; a 10-0 thread of 200 segments through the top wall of
// each end; two forceps from simcore::toolParts (default forceps). Over the
// benchmark's 0.2 s, forceps 0 grasps the top of vessel a's cut end, pulls it,
// holds it (hand tremor) and releases it, the wall relaxing back and then lying
// still; forceps 1 holds the thread's tail and pulls the thread through both
// stitches at 2 mm/s, its tension tugging the wall of vessel b at the exit hole;
// a needle swings its tip through vessel a's wall. Each step lists the vessel
// nodes that really moved (compact-support deformation fields, as a relaxation
// solver with a region cut-off produces), so partial refits are measured honestly.
#include <simcore/math/vec.h>
#include <simcore/tracker/tracker_sample.h>

#include <array>
#include <cstdint>
#include <vector>

namespace microsim::bench::collision {

using simcore::Vec3;
using Tri = std::array<std::int32_t, 3>;

struct SceneSize {
    int vesselNodes = 3000;  // passed to simcore::vesselPreset (approximate node count per vessel)
    int threadSegments = 200;
    int needleSegments = 8;
};

// One step of a real simulation run (bench_collision_recorded.h): the shapes
// and poses the collision stage would see.
struct RecordedFrame {
    std::vector<Vec3> a, b;            // vessel nodes, mm
    std::vector<Vec3> needle, thread;  // needle polygon tip first, thread nodes from the swage, mm
    std::array<simcore::Pose, 2> pose; // instrument tool frames
    std::array<double, 2> jaw{1.0, 1.0};
    bool lead = false;                 // the step before a recording window: replayed untimed
};

struct Scene {
    explicit Scene(const SceneSize& size);
    // A recorded run instead of the synthetic motion: advance(k) shows frame k.
    // Both vessels must share one mesh layout (the shipped scenes' do).
    Scene(const std::vector<RecordedFrame>& frames, const std::vector<Tri>& triangles);
    // Moves everything to step k's shapes (k = 0 is the first step); keeps the
    // previous step's vessel and needle positions for the swept queries, and lists
    // the vessel nodes whose positions changed.
    void advance(int k);
    // The frame advance() showed is a window's lead (recorded runs only): the
    // engines refit on it untimed and run no queries.
    bool lead = false;
    int frameCount() const { return frames_ ? static_cast<int>(frames_->size()) : 0; }

    static constexpr double dt = 1e-3;           // s, one simulation step
    static constexpr double threadRadius = 0.01; // mm, 10-0 nylon (0.02 mm diameter)
    static constexpr double graspRadius = 0.1;   // mm, ball at a forceps tip

    SceneSize size;
    std::vector<Tri> vesselTriangles;            // shared by both vessels (same layout)
    std::vector<Vec3> restA, restB;              // mm
    std::vector<Vec3> posA, posB, prevA, prevB;  // mm
    std::vector<std::int32_t> movedA, movedB;    // nodes whose position changed in the last advance()
    std::vector<Vec3> thread;                    // threadSegments + 1 nodes, mm (all move every step)
    std::vector<Vec3> needle, prevNeedle;        // needleSegments + 1 nodes, tip first, mm
    std::vector<Tri> forcepsTriangles;           // upper jaw, lower jaw, shaft (simcore::toolParts)
    std::vector<Vec3> forcepsRest;               // tool frame, mm
    std::array<std::vector<Vec3>, 2> forceps;    // world positions, mm
    std::array<Vec3, 2> tip;                     // forceps tips, mm

    // The thread's fixed path (it slides along it): arc length -> point, mm.
    std::vector<double> pathS;
    std::vector<Vec3> pathX;
    Vec3 pathPoint(double s) const;

private:
    void buildForceps();
    const std::vector<RecordedFrame>* frames_ = nullptr;
};

}  // namespace microsim::bench::collision
