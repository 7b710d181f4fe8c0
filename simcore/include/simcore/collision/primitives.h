#pragma once
// The primitives a sphere tree is built over: indices into an external positions
// array (a MassSpringState's positions, a suture's nodes, a tool's world-space
// vertices), so a deforming object is collided where it is, without copies.
#include <simcore/math/vec.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace simcore {

enum class PrimitiveKind : std::uint8_t {
    Point,     // a node, inflated by the radius to a ball
    Capsule,   // a segment between two nodes, inflated to a capsule (thread, needle edge)
    Triangle,  // a surface triangle, inflated to a slab of half-thickness radius
};

struct PrimitiveList {
    PrimitiveKind kind = PrimitiveKind::Triangle;
    // Node indices per primitive: Point uses [0], Capsule [0] and [1], Triangle all
    // three. Unused slots repeat the last used index, so code that walks all three
    // slots (bounding spheres) stays branch-free.
    std::vector<std::array<std::int32_t, 3>> nodes;
    double radius_mm = 0.0;  // inflation of every primitive, mm (thread radius, tool skin)

    std::size_t size() const { return nodes.size(); }
    int nodesPerPrimitive() const { return kind == PrimitiveKind::Point ? 1 : kind == PrimitiveKind::Capsule ? 2 : 3; }
};

PrimitiveList trianglePrimitives(const std::vector<std::array<std::int32_t, 3>>& triangles, double radius_mm = 0.0);
PrimitiveList capsulePrimitives(const std::vector<std::array<std::int32_t, 2>>& segments, double radius_mm);
// Segments i-(i+1) of a chain of nodeCount nodes (a suture, a needle's polyline).
PrimitiveList polylineCapsules(int nodeCount, double radius_mm, int firstNode = 0);
PrimitiveList pointPrimitives(const std::vector<std::int32_t>& nodes, double radius_mm = 0.0);

// Throws DefinitionError("PrimitiveList.nodes", ...) naming the first primitive
// whose index is outside [0, nodeCount), or for a negative radius.
void validate(const PrimitiveList& primitives, std::size_t nodeCount);

}  // namespace simcore
