#pragma once
// A tube around a polyline (the suture, the needle body) as triangles, with
// rotation-minimising frames so the tube does not twist where the line bends.
#include <cstdint>
#include <vector>

namespace ui::viewport {

struct TubeGeometry {
    std::vector<float> positions;         // x, y, z per vertex, mm
    std::vector<std::uint32_t> indices;   // triangles
};

// points: x, y, z per polyline vertex (at least 2, else an empty tube). The
// topology depends only on the vertex count and `sides`.
TubeGeometry buildTube(const std::vector<float>& points, float radius_mm, int sides = 6);

// The polyline with the vertices dropped that lie within tolerance_mm of the chord
// that replaces them (end points always kept, at most maxSpan segments per chord).
// The suture's 0.1 mm segments are finer than the screen needs where it lies
// straight; each dropped vertex saves a ring of tube triangles and their shadow.
std::vector<float> simplifyPolyline(const std::vector<float>& points, float tolerance_mm, int maxSpan);

// Points along a circular arc in the x-y plane centred on the origin, from angle 0
// counter-clockwise over arc_rad, then a short sharpening taper is left to the caller.
std::vector<float> arcPoints(double radius_mm, double arc_rad, int segments);

}  // namespace ui::viewport
