#include <simcore/metrics/stitch_log.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace simcore {

StitchLog::StitchLog(std::vector<StitchVessel> vessels) : vessels_(std::move(vessels)) {}

void StitchLog::reset()
{
    stitches_.clear();
    entry_ = OpenEntry{};
    backWall_ = 0;
}

int StitchLog::vesselIndex(const std::string& name) const
{
    for (std::size_t v = 0; v < vessels_.size(); ++v)
        if (vessels_[v].name == name) return static_cast<int>(v);
    return -1;
}

Vec3 StitchLog::restPointOf(int vessel, int triangle, const Vec3& barycentric) const
{
    const MassSpringTemplate& m = *vessels_[vessel].mesh;
    if (triangle < 0 || triangle >= static_cast<int>(m.triangles.size())) return vessels_[vessel].cutCentre_mm;
    const auto& tri = m.triangles[triangle];
    return barycentric.x() * m.restPositions[tri[0]] + barycentric.y() * m.restPositions[tri[1]] +
           barycentric.z() * m.restPositions[tri[2]];
}

double StitchLog::biteOf(int vessel, const Vec3& restPoint) const
{
    const StitchVessel& v = vessels_[vessel];
    return (v.cutCentre_mm - restPoint).dot(v.axis);
}

double StitchLog::angleOf(int vessel, const Vec3& restPoint) const
{
    const StitchVessel& v = vessels_[vessel];
    Vec3 r = restPoint - v.cutCentre_mm;
    r -= r.dot(v.axis) * v.axis;
    // One frame for every vessel, so the two ends of a stitch agree on where it is.
    const Vec3 a0 = vessels_.front().axis;
    Vec3 up = Vec3::UnitZ() - Vec3::UnitZ().dot(a0) * a0;
    if (up.norm() < 1e-6) up = Vec3::UnitY() - Vec3::UnitY().dot(a0) * a0;
    up.normalize();
    const Vec3 side = a0.cross(up);
    return std::atan2(r.dot(side), r.dot(up)) * 180.0 / std::numbers::pi;
}

double StitchLog::alongOf(int vessel, const Vec3& restPoint) const
{
    const StitchVessel& v = vessels_[vessel];
    if (!v.flat) return angleOf(vessel, restPoint) * std::numbers::pi / 180.0 * vessels_.front().outerRadius_mm;
    // Across the sheet: the cut edge's direction, one for both halves of the slit.
    const Vec3 a0 = vessels_.front().axis;
    Vec3 up = Vec3::UnitZ() - Vec3::UnitZ().dot(a0) * a0;
    if (up.norm() < 1e-6) up = Vec3::UnitY() - Vec3::UnitY().dot(a0) * a0;
    const Vec3 across = a0.cross(up.normalized());
    return (restPoint - v.cutCentre_mm).dot(across);
}

Stitch& StitchLog::current(double t)
{
    if (stitches_.empty() || stitches_.back().complete) {
        stitches_.emplace_back();
        stitches_.back().start_s = t;
    }
    return stitches_.back();
}

void StitchLog::observe(const SimEvent& e, std::vector<SimEvent>& derived)
{
    const bool isEntry = e.type == "needle_entry";
    if (!isEntry && e.type != "needle_exit") return;
    const int v = vesselIndex(e.text("object"));
    if (v < 0) return;
    const std::string face = e.text("face");
    if (face != "outer" && face != "lumen") return;  // a cut-end or clamp face is no wall pass
    const Vec3 restPoint = restPointOf(v, static_cast<int>(e.number("triangle", -1)), e.vector("barycentric"));
    if (isEntry) {
        entry_ = OpenEntry{true, v, face == "outer", restPoint, e.number("angle_error_deg"), e.t};
        return;
    }
    // An exit through the face it came in by is a partial-thickness bite: no pass.
    const bool through = entry_.open && entry_.vessel == v && (face == "lumen") == entry_.fromOuter;
    const OpenEntry in = entry_;
    entry_.open = false;
    if (!through) return;

    Stitch& st = current(in.t);
    StitchPass pass;
    pass.vessel = vessels_[v].name;
    pass.inward = in.fromOuter;
    pass.bite_mm = biteOf(v, in.restPoint);
    pass.angle_deg = vessels_[v].flat ? 0.0 : angleOf(v, in.restPoint);
    pass.along_mm = alongOf(v, in.restPoint);
    pass.entryAngleError_deg = in.angleError_deg;
    pass.exitAngleError_deg = e.number("angle_error_deg");
    pass.entry_s = in.t;
    pass.exit_s = e.t;
    const bool backWall = !st.passes.empty() && st.passes.back().vessel == pass.vessel && st.passes.back().inward && !pass.inward;
    st.passes.push_back(pass);
    derived.push_back(SimEvent{e.t, "full_thickness_pass", {}}
                          .with("object", pass.vessel)
                          .with("direction", std::string(pass.inward ? "inward" : "outward"))
                          .with("bite_mm", pass.bite_mm)
                          .with("position_deg", pass.angle_deg)
                          .with("entry_angle_error_deg", pass.entryAngleError_deg)
                          .with("exit_angle_error_deg", pass.exitAngleError_deg));
    if (backWall) {
        st.backWallCatch = true;
        ++backWall_;
        derived.push_back(SimEvent{e.t, "back_wall_catch", {}}.with("object", pass.vessel).with("point_mm", e.vector("point_mm")));
    }
    if (st.passes.front().vessel != pass.vessel) {
        st.complete = true;
        st.complete_s = e.t;
        derived.push_back(SimEvent{e.t, "stitch_complete", {}}
                              .with("stitch", double(completeCount() - 1))
                              .with("bite_mm", st.firstBite_mm())
                              .with("bite_second_mm", st.secondBite_mm())
                              .with("position_deg", st.passes.front().angle_deg));
    }
}

void StitchLog::setKnot(int stitch, const std::string& label, int throws, double loop_mm)
{
    int k = 0;
    for (Stitch& st : stitches_) {
        if (!st.complete) continue;
        if (k++ != stitch) continue;
        st.knot = label;
        st.knotThrows = throws;
        st.knotLoop_mm = loop_mm;
    }
}

void StitchLog::setEndGap(int stitch, double gap_mm)
{
    int k = 0;
    for (Stitch& st : stitches_)
        if (st.complete && k++ == stitch) st.endGap_mm = gap_mm;
}

int StitchLog::rimNode(int vessel, double along_mm) const
{
    const StitchVessel& v = vessels_[vessel];
    const auto& rest = v.mesh->restPositions;
    // The cut end: the nodes nearest the cut plane; of those the outer layer
    // (farthest from the axis; on a sheet, the upper face).
    auto outward = [&](const Vec3& p) {
        if (v.flat) return p.z();
        const Vec3 r = p - v.cutCentre_mm;
        return (r - r.dot(v.axis) * v.axis).norm();
    };
    double nearCut = 1e300, outer = -1e300;
    for (const Vec3& p : rest) nearCut = std::min(nearCut, biteOf(vessel, p));
    const double tol = 1e-6 * (1.0 + v.outerRadius_mm);
    for (const Vec3& p : rest)
        if (biteOf(vessel, p) < nearCut + tol) outer = std::max(outer, outward(p));
    int best = -1;
    double bestDist = 1e300;
    for (int i = 0; i < static_cast<int>(rest.size()); ++i) {
        if (biteOf(vessel, rest[i]) >= nearCut + tol || outward(rest[i]) < outer - tol) continue;
        double d = std::abs(alongOf(vessel, rest[i]) - along_mm);
        if (!v.flat) d = std::min(d, 2.0 * std::numbers::pi * vessels_.front().outerRadius_mm - d);  // round the circle
        if (d < bestDist) bestDist = d, best = i;
    }
    return best;
}

int StitchLog::completeCount() const
{
    return static_cast<int>(std::count_if(stitches_.begin(), stitches_.end(), [](const Stitch& s) { return s.complete; }));
}

std::vector<MetricValue> StitchLog::values(double endTime_s) const
{
    std::vector<double> entry, exit, bite, bite2, symmetry, position, along, loops, perStitch, throws, gaps;
    std::vector<std::string> knots;
    std::vector<const Stitch*> done;
    for (const Stitch& st : stitches_)
        if (st.complete) done.push_back(&st);
    for (std::size_t k = 0; k < done.size(); ++k) {
        const Stitch& st = *done[k];
        entry.push_back(st.passes.front().entryAngleError_deg);
        exit.push_back(st.passes.back().exitAngleError_deg);
        bite.push_back(st.firstBite_mm());
        bite2.push_back(st.secondBite_mm());
        symmetry.push_back(std::abs(st.firstBite_mm() - st.secondBite_mm()));
        position.push_back(st.passes.front().angle_deg);
        along.push_back(st.passes.front().along_mm);
        knots.push_back(st.knot);
        throws.push_back(st.knotThrows);
        loops.push_back(st.knotLoop_mm);
        gaps.push_back(st.endGap_mm);
        // A stitch lasts until the next one starts (its knot and any cutting belong to it).
        const double end = k + 1 < done.size() ? done[k + 1]->start_s : endTime_s;
        perStitch.push_back(end - st.start_s);
    }
    // Spacing: arc along the outer surface between stitches next to each other
    // around the circumference; the gap that closes the circle is not a spacing
    // until the stitches go all the way round (then it is the last one).
    std::vector<double> sorted = along, spacing;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 1; k < sorted.size(); ++k) spacing.push_back(sorted[k] - sorted[k - 1]);
    const bool round = !vessels_.empty() && !vessels_.front().flat;
    if (round && sorted.size() >= 3) {
        const double wrap = 2.0 * std::numbers::pi * vessels_.front().outerRadius_mm - (sorted.back() - sorted.front());
        const double widest = *std::max_element(spacing.begin(), spacing.end());
        if (wrap <= 1.5 * widest) spacing.push_back(wrap);
    }
    double evenness = 0.0;
    if (spacing.size() >= 2) {
        double mean = 0.0, var = 0.0;
        for (double s : spacing) mean += s;
        mean /= double(spacing.size());
        for (double s : spacing) var += (s - mean) * (s - mean);
        evenness = mean > 0.0 ? std::sqrt(var / double(spacing.size())) / mean : 0.0;
    }
    return {
        {"stitches", "count", std::int64_t(done.size())},
        {"entry_angle_error_deg", "deg", entry},
        {"exit_angle_error_deg", "deg", exit},
        {"bite_mm", "mm", bite},
        {"bite_second_mm", "mm", bite2},
        {"bite_symmetry_mm", "mm", symmetry},
        {"stitch_position_deg", "deg", position},
        {"stitch_position_mm", "mm", along},
        {"stitch_spacing_mm", "mm", spacing},
        {"spacing_unevenness", "", evenness},
        {"back_wall_catches", "count", std::int64_t(backWall_)},
        {"knots", "", knots},
        {"knot_throws", "count", throws},
        {"knot_loop_mm", "mm", loops},
        {"end_gap_mm", "mm", gaps},
        {"time_per_stitch_s", "s", perStitch},
    };
}

}  // namespace simcore
