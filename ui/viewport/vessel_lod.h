#pragma once
// The drawn mesh of a ring-structured vessel (simcore::RenderRings): fewer rings far
// from the ends, and the lumen only as deep as an eye can look into an open end.
// Every drawn vertex is a physics node, so the drawn surface moves with the
// simulation; only which nodes and triangles are drawn changes. Plain math on the
// snapshot's arrays: no Qt3D.
#include <simcore/runtime/render_snapshot.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ui::viewport {

struct RingDetail {
    // Every ring within this centreline distance of either end is drawn, mm: the cut
    // end is where the needle passes and the wall's thickness shows.
    float fullDetailNearEnds_mm = 0.8f;
    // Elsewhere rings are skipped while the drawn ones stay at most this far apart, mm
    // (the physics rings of a 1 mm artery are 0.1 mm apart: 10 px at x10).
    float maxSpacing_mm = 0.32f;
};

// Which rings a vessel is drawn with, chosen once per topology.
struct RingPlan {
    simcore::RenderRings rings;
    std::vector<int> drawn;  // ascending ring indices; the first and last ring always
};

// Whether the object's surfaces are the vessel builder's tube (outer wall and lumen
// between every pair of neighbouring rings, in its node order), so a RingPlan can
// replace them. False for a sheet, a torn mesh or an object without rings.
bool isRingTube(const simcore::RenderObject& o);

// The rings to draw, from the object's positions (its centreline at that moment).
RingPlan planRings(const simcore::RenderObject& o, const RingDetail& detail = {});

// Triangles of one hull between drawn rings drawn[from] .. drawn[to] (to > from),
// wound as the builder winds that hull (counter-clockwise seen from outside the
// material: the outer wall faces away from the axis, the lumen towards it).
std::vector<std::uint32_t> hullBands(const RingPlan& plan, int hull, int from, int to);

// How much of the lumen is drawn: bands of drawn rings from each end.
struct LumenCut {
    int fromStart = 0;  // bands drawn from ring drawn[0]
    int fromEnd = 0;    // bands drawn from ring drawn.back()
    bool whole(const RingPlan& plan) const { return fromStart + fromEnd >= int(plan.drawn.size()) - 1; }
    bool operator==(const LumenCut&) const = default;
};

// The centreline depth (mm) of lumen an eye at `eye` can see through the opening at
// one end (start: ring 0), from the opening's diameter and the angle between the
// line of sight and the vessel's axis there; `marginAngle_rad` tilts the line of
// sight towards the axis, for rays off the opening's centre and for motion before
// the next update. 0 when the eye is behind the end's plane.
float visibleLumenDepth(const std::vector<float>& positions, const RingPlan& plan, bool start, const Eigen::Vector3f& eye,
                        float marginAngle_rad);

// Bands from each end that cover the deepest visible depth over the given eyes plus
// `margin_mm`.
LumenCut lumenCut(const std::vector<float>& positions, const RingPlan& plan, const std::vector<Eigen::Vector3f>& eyes,
                  float margin_mm = 0.3f, float marginAngle_rad = 0.07f);

// The drawn lumen for a cut: its bands from both ends.
std::vector<std::uint32_t> lumenTriangles(const RingPlan& plan, const LumenCut& cut);
// Discs (fans over the lumen's ring) where the drawn lumen stops, facing the opening
// they are seen through, so that a line of sight past the cut meets the lumen's
// colour rather than the inside of the culled outer wall. Empty if the whole lumen is drawn.
std::vector<std::uint32_t> lumenPlugs(const RingPlan& plan, const LumenCut& cut);

}  // namespace ui::viewport
