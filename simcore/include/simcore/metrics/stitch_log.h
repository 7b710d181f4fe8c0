#pragma once
// Stitches as a supervisor counts them, from the needle's wall crossings.
//
// A pass is the needle going through one wall: an entry on one face of a
// vessel and the next exit on the opposite face of the same vessel (outer to
// lumen or lumen to outer). A stitch is complete when it has passed through two
// different vessels (A from outside in, B from inside out, or the reverse). A
// second pass through the vessel the stitch is still in, before the stitch has
// reached the other vessel, went through its back wall: a back-wall catch.
//
// Bite and position are measured in the tissue's material frame (the pierced
// face's barycentric point on the rest mesh), so they are what was taken, not
// how the tissue happened to be stretched when it was taken:
//   bite = axial distance of the point from the vessel's cut plane,
//   angle = position around the anastomosis axis (the first vessel's axis),
//           from the scene's +z projected onto the cross-section;
//   along = position along the cut edge (the arc for a vessel, the distance
//           across a flat membrane), what stitch spacing is measured in.
#include <simcore/metrics/run_metrics.h>
#include <simcore/runtime/sim_event.h>
#include <simcore/tissue/mass_spring.h>

#include <string>
#include <vector>

namespace simcore {

struct StitchVessel {
    std::string name;
    const MassSpringTemplate* mesh = nullptr;  // rest positions and tagged triangles
    Vec3 cutCentre_mm = Vec3::Zero();          // centre of the cut end's ring, rest frame
    Vec3 axis = Vec3::UnitX();                 // unit, from the clamp towards the cut
    double outerRadius_mm = 0.5;
    double wallThickness_mm = 0.125;
    bool flat = false;  // a membrane: positions run along the straight cut edge, not round an axis
};

struct StitchPass {
    std::string vessel;
    bool inward = true;        // outer face to lumen
    double bite_mm = 0.0;      // entry point's distance from the cut plane
    double angle_deg = 0.0;    // entry point around the anastomosis axis, (-180, 180]; 0 on a membrane
    double along_mm = 0.0;     // entry point along the cut edge: arc from the +z line, or across a membrane
    double entryAngleError_deg = 0.0;
    double exitAngleError_deg = 0.0;
    double entry_s = 0.0, exit_s = 0.0;
};

struct Stitch {
    std::vector<StitchPass> passes;  // in order; the first and the last go through different vessels when complete
    bool complete = false;
    bool backWallCatch = false;
    double start_s = 0.0;     // first entry
    double complete_s = 0.0;  // exit of the pass that completed it
    // Filled by the knot recogniser once the stitch is tied (label as in suture/knot.h).
    std::string knot = "none";
    int knotThrows = 0;
    double knotLoop_mm = 0.0;
    // Filled at the end of the run: distance between the two vessels' cut-end
    // outer rims at the stitch's position (how far the ends are drawn together).
    double endGap_mm = 0.0;

    double firstBite_mm() const { return passes.empty() ? 0.0 : passes.front().bite_mm; }
    double secondBite_mm() const { return passes.empty() ? 0.0 : passes.back().bite_mm; }
};

class StitchLog {
public:
    StitchLog() = default;
    explicit StitchLog(std::vector<StitchVessel> vessels);
    void reset();
    // Feed every event in step order. Derived events (full_thickness_pass,
    // back_wall_catch, stitch_complete) are appended to derived.
    void observe(const SimEvent& e, std::vector<SimEvent>& derived);
    void setKnot(int stitch, const std::string& label, int throws, double loop_mm);
    void setEndGap(int stitch, double gap_mm);
    // The rest mesh's node on the cut end's outer rim nearest a position along
    // the cut edge (alongOf's measure): where the two ends of a stitch meet.
    int rimNode(int vessel, double along_mm) const;

    const std::vector<Stitch>& stitches() const { return stitches_; }  // the last may be incomplete
    int completeCount() const;
    int backWallCatches() const { return backWall_; }
    // Material-frame bite and angle of a face point (exposed for tests and tools).
    double biteOf(int vessel, const Vec3& restPoint) const;
    double angleOf(int vessel, const Vec3& restPoint) const;
    double alongOf(int vessel, const Vec3& restPoint) const;
    int vesselIndex(const std::string& name) const;

    // Keys: README, "Metrics" (stitches, entry_angle_error_deg, ..., knots).
    std::vector<MetricValue> values(double endTime_s) const;

private:
    struct OpenEntry {
        bool open = false;
        int vessel = -1;
        bool fromOuter = true;
        Vec3 restPoint = Vec3::Zero();
        double angleError_deg = 0.0;
        double t = 0.0;
    };
    Vec3 restPointOf(int vessel, int triangle, const Vec3& barycentric) const;
    Stitch& current(double t);

    std::vector<StitchVessel> vessels_;
    std::vector<Stitch> stitches_;
    OpenEntry entry_;
    int backWall_ = 0;
};

}  // namespace simcore
