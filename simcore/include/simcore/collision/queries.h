#pragma once
// Queries against sphere trees. Each appends its hits to `out` (never clears it),
// so one step's hits of many probes can share one array. Every query has a
// brute-force twin in brute_force.h that tests every primitive with the same exact
// primitive code: a tree query returns exactly the twin's hits (tests check this).
//
// Contact rule: two primitives touch when the distance between their cores
// (node, segment, triangle) is at most the sum of their radii (PrimitiveList::radius_mm
// and a probe's radius).
#include <simcore/collision/sphere_tree.h>

#include <limits>

namespace simcore {

// A primitive of a tree against a probe sphere (grasp: the nodes or faces inside a jaw tip's ball).
struct PrimitiveHit {
    std::int32_t primitive = -1;
    Vec3 point;            // closest point on the primitive's core, mm
    Vec3 normal;           // unit, from the primitive towards the probe's centre
    double distance = 0;   // core-to-centre distance, mm
    double depth = 0;      // probe radius + primitive radius - distance, mm (>= 0)
};
void querySphere(const SphereTree& tree, std::span<const Vec3> positions, const Sphere& probe,
                 std::vector<PrimitiveHit>& out);

// A segment crossing a tree's triangles (pierce: where a needle edge passes through a face).
struct SegmentHit {
    std::int32_t triangle = -1;
    double t = 0;          // parameter along p0 -> p1 of the crossing, [0, 1]
    Vec3 point;            // mm
    Vec3 barycentric;      // on the triangle's nodes [0], [1], [2]
    bool frontFace = false;  // p0 -> p1 runs against the triangle's normal (enters the material)
};
// Triangle trees only (other kinds append nothing). Hits sorted by t.
void querySegment(const SphereTree& triangles, std::span<const Vec3> positions, const Vec3& p0, const Vec3& p1,
                  std::vector<SegmentHit>& out);

// A pair of touching primitives of two trees (thread self-contact, thread–jaw, prodding).
struct PairHit {
    std::int32_t a = -1, b = -1;  // primitive indices in the first and second tree
    Vec3 onA, onB;                // closest points on the cores, mm
    Vec3 normal;                  // unit, from b towards a
    double distance = 0;          // core distance, mm
    double depth = 0;             // radiusA + radiusB - distance, mm (>= 0)
};
void queryPairs(const SphereTree& a, std::span<const Vec3> positionsA, const SphereTree& b,
                std::span<const Vec3> positionsB, std::vector<PairHit>& out);
// A tree against itself; pairs sharing a node (adjacent thread segments, neighbouring
// faces) are never contacts. Each pair is reported once with a < b.
void querySelf(const SphereTree& tree, std::span<const Vec3> positions, std::vector<PairHit>& out);

// Closest primitive to a point, measured to the inflated surface (core distance
// minus the primitive radius, negative inside). Ties go to the lower primitive index.
struct ClosestHit {
    bool found = false;
    std::int32_t primitive = -1;
    Vec3 point;            // closest point on the core, mm
    double distance = 0;   // mm, minus radius_mm
};
ClosestHit closestPrimitive(const SphereTree& tree, std::span<const Vec3> positions, const Vec3& p,
                            double maxDistance = std::numeric_limits<double>::infinity());

// A segment moving linearly from p0-p1 to q0-q1 over the step against triangles
// whose nodes move linearly from `previous` to `positions` (the tree refitted on
// `positions`). Every triangle the segment touches during the step, with its time
// of first contact; sorted by time, so a needle edge crossing a wall in one step
// reports its entry face (entering) before its exit face. Triangle cores only
// (radius_mm is ignored: a face is crossed, not approached).
struct SweptHit {
    std::int32_t triangle = -1;
    double toi = 0;        // time of first contact, fraction of the step [0, 1]
    double s = 0;          // parameter along the segment of the contact, [0, 1]
    Vec3 point;            // at toi, mm
    Vec3 barycentric;      // at toi
    bool entering = false; // moves against the triangle's normal relative to it
};
void querySweptSegment(const SphereTree& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, std::vector<SweptHit>& out);
// The same with the triangles' largest node displacement over the step given
// (>= maxDisplacement(previous, positions), mm), so that many segments against one
// object pay for it once; a caller that knows which nodes moved computes it from those.
void querySweptSegment(const SphereTree& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       double maxMotion, const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                       std::vector<SweptHit>& out);

// Largest node displacement between two position arrays, mm: the inflation that makes
// a tree refitted on `positions` bound the whole step's motion.
double maxDisplacement(std::span<const Vec3> previous, std::span<const Vec3> positions);
// Over the listed nodes only (the others did not move), mm.
double maxDisplacement(std::span<const Vec3> previous, std::span<const Vec3> positions,
                       std::span<const std::int32_t> movedNodes);

}  // namespace simcore
