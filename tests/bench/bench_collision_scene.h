#pragma once
// The collision benchmark's stand-in for the end-to-end-1mm scene (which does not
// exist yet): two vessel ends facing each other across x = 0, deformed every step
// by a smooth moving grab-like displacement field, a thread spiralling through
// both walls and back across itself, a 3/8-circle needle swinging its tip through
// the wall of vessel a, and two forceps prodding the vessels' tops.
#include <simcore/math/vec.h>

#include <array>
#include <cstdint>
#include <vector>

namespace microsim::bench::collision {

using simcore::Vec3;
using Tri = std::array<std::int32_t, 3>;

struct SceneSize {
    int rings = 63;         // per hull; 2 * rings * nodesPerRing nodes per vessel
    int nodesPerRing = 24;
    int threadSegments = 100;
    int needleSegments = 8;
    int jawSections = 20;   // 8 triangles per section per jaw, two jaws per forceps
};

struct Scene {
    explicit Scene(const SceneSize& size);
    // Moves everything to step k's shapes (k = 0 is the first step); keeps the
    // previous step's vessel and needle positions for the swept queries.
    void advance(int k);

    static constexpr double dt = 1e-3;           // s, one simulation step
    static constexpr double threadRadius = 0.01; // mm, 10-0 nylon (0.02 mm diameter)
    static constexpr double graspRadius = 0.1;   // mm, ball at a forceps tip

    SceneSize size;
    std::vector<Tri> vesselTriangles;            // shared by both vessels (same layout)
    std::vector<Vec3> restA, restB;              // mm
    std::vector<Vec3> posA, posB, prevA, prevB;  // mm
    std::vector<Vec3> thread;                    // threadSegments + 1 nodes, mm
    std::vector<Vec3> needle, prevNeedle;        // needleSegments + 1 nodes, tip first, mm
    std::vector<Tri> forcepsTriangles;
    std::vector<Vec3> forcepsRest;               // tip at the origin, jaws along +x
    std::array<std::vector<Vec3>, 2> forceps;    // world positions, mm
    std::array<Vec3, 2> tip;                     // forceps tips, mm
};

}  // namespace microsim::bench::collision
