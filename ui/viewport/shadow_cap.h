#pragma once
// Shadow-only caps that close a vessel's open ends, so that the vessel casts its
// planar shadow as a closed surface: then one winding of the flattened mesh covers
// the shadow exactly once (see scene_effect.h), where the open tube needed both.
#include <cstdint>
#include <vector>

namespace ui::viewport {

// Triangles (the surface's own global node indices) fanning every boundary loop of
// a surface, each loop in the direction its triangles run along it. For an end
// annulus wound counter-clockwise seen from outside the material, the fan over its
// outer loop faces outwards like the annulus and covers the annulus and the
// lumen's opening; the fan over the inner loop faces the other way (only one of
// the two is drawn at a time, whichever faces the lamp). Loops that do not close
// (a non-manifold boundary) are skipped. Empty if the surface has no boundary.
std::vector<std::uint32_t> boundaryCaps(const std::vector<std::uint32_t>& triangles);

}  // namespace ui::viewport
