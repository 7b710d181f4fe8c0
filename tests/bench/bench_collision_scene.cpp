#include "bench_collision_scene.h"

#include <simcore/tissue/vessel_builder.h>
#include <simcore/tools/tool_geometry.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace microsim::bench::collision {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double cutX = 0.1;         // mm, each cut end's distance from x = 0
constexpr double threadH = 0.0275;   // mm, thread segment length (200 segments: 5.5 mm)
constexpr double pullSpeed = 2.0;    // mm/s, thread pulled through the stitches
constexpr int holdNode = 170;        // thread node between forceps 1's jaws
constexpr double tipBack = 0.2;      // mm, the thread lies this far behind the jaw tips

double smoothstep(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3 - 2 * u);
}

// Compact-support weight: 1 at the centre, 0 (exactly) at rest distance >= R.
double bump(const Vec3& rest, const Vec3& centre, double R)
{
    const double q = (rest - centre).squaredNorm() / (R * R);
    return q >= 1 ? 0.0 : (1 - q) * (1 - q);
}

// Forceps 0's pull on vessel a: up and towards the gap over 50 ms, held with a
// 5 um tremor, released at 90 ms and relaxing (8 ms time constant) until it is
// below 0.1 um, then exactly still.
Vec3 grabDisplacement(double t)
{
    const Vec3 pull(0.1, 0.0, 0.25);
    const Vec3 tremor = 0.005 * Vec3(std::sin(2 * pi * 9 * t), std::sin(2 * pi * 11 * t + 1), std::sin(2 * pi * 7 * t + 2));
    const double tr = 0.09;
    if (t <= tr) return smoothstep(t / 0.05) * pull + smoothstep(t / 0.05) * tremor;
    const Vec3 atRelease = pull + 0.005 * Vec3(std::sin(2 * pi * 9 * tr), std::sin(2 * pi * 11 * tr + 1), std::sin(2 * pi * 7 * tr + 2));
    const double f = std::exp(-(t - tr) / 0.008);
    return f * atRelease.norm() < 1e-4 ? Vec3::Zero() : Vec3(f * atRelease);
}

// Uniform Catmull-Rom through the points (end points doubled).
Vec3 catmullRom(const std::vector<Vec3>& c, double u)
{
    const int n = static_cast<int>(c.size());
    const int i = std::clamp(static_cast<int>(u), 0, n - 2);
    const double t = u - i;
    const Vec3& p0 = c[std::max(i - 1, 0)];
    const Vec3& p1 = c[i];
    const Vec3& p2 = c[i + 1];
    const Vec3& p3 = c[std::min(i + 2, n - 1)];
    const double t2 = t * t, t3 = t2 * t;
    return 0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
}

simcore::Quat frame(const Vec3& x, const Vec3& zHint)
{
    const Vec3 ex = x.normalized();
    const Vec3 ez = (zHint - zHint.dot(ex) * ex).normalized();
    Eigen::Matrix3d m;
    m.col(0) = ex;
    m.col(1) = ez.cross(ex);
    m.col(2) = ez;
    return simcore::Quat(m);
}

}  // namespace

Vec3 Scene::pathPoint(double s) const
{
    const auto it = std::upper_bound(pathS.begin(), pathS.end(), s);
    const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - pathS.begin()), 1, pathS.size() - 1);
    const double f = (s - pathS[j - 1]) / (pathS[j] - pathS[j - 1]);
    return pathX[j - 1] + f * (pathX[j] - pathX[j - 1]);
}

void Scene::buildForceps()
{
    for (const auto& part : simcore::toolParts(simcore::defaultForcepsDef(), 0.0)) {
        const int base = static_cast<int>(forcepsRest.size());
        forcepsRest.insert(forcepsRest.end(), part.vertices.begin(), part.vertices.end());
        for (const auto& t : part.triangles) forcepsTriangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
}

Scene::Scene(const std::vector<RecordedFrame>& frames, const std::vector<Tri>& triangles) : frames_(&frames)
{
    const RecordedFrame& f = frames.front();
    size.vesselNodes = static_cast<int>(f.a.size());
    size.threadSegments = static_cast<int>(f.thread.size()) - 1;
    size.needleSegments = static_cast<int>(f.needle.size()) - 1;
    vesselTriangles = triangles;
    restA = f.a;
    restB = f.b;
    buildForceps();
    advance(0);
    prevA = posA;
    prevB = posB;
    prevNeedle = needle;
    movedA.clear();
    movedB.clear();
}

Scene::Scene(const SceneSize& s) : size(s)
{
    simcore::VesselDef d = simcore::vesselPreset(s.vesselNodes);
    d.origin = {-cutX - d.length_mm, 0, 0};
    d.axis = {1, 0, 0};
    const auto a = simcore::buildVessel(d);
    d.origin = {cutX + d.length_mm, 0, 0};
    d.axis = {-1, 0, 0};
    const auto b = simcore::buildVessel(d);
    vesselTriangles = a.mesh.triangles;
    restA = a.mesh.restPositions;
    restB = b.mesh.restPositions;
    posA = prevA = restA;
    posB = prevB = restB;

    buildForceps();

    // The stitch: from the needle side down through vessel a's top wall 0.2 mm from
    // its cut end, across the gap in the lumen, up through vessel b's top wall, over
    // a loop that lies on the strand (a throw being formed) to the tail.
    const double wallMid = 0.5 - 0.0625;
    const std::vector<Vec3> ctrl = {{-2.5, -1.0, 2.0}, {-1.4, -0.4, 1.5}, {-0.6, 0, 0.9}, {-0.3, 0, wallMid},
                                    {-0.15, 0, 0.2},   {0, 0, 0.15},      {0.15, 0, 0.2},   {0.3, 0, wallMid},
                                    {0.5, 0, 0.9},     {1.0, 0.3, 1.2},   {1.6, 0.7, 1.0},  {1.5, 0.0, 1.15},
                                    {1.0, 0.3, 1.215}, {0.8, 0.8, 1.3},   {1.6, 1.4, 1.3},  {2.6, 1.6, 1.2},
                                    {3.6, 1.8, 1.1}};
    const int samples = 200 * static_cast<int>(ctrl.size());
    for (int i = 0; i <= samples; ++i) {
        const Vec3 x = catmullRom(ctrl, double(ctrl.size() - 1) * i / samples);
        pathS.push_back(pathX.empty() ? 0.0 : pathS.back() + (x - pathX.back()).norm());
        pathX.push_back(x);
    }
    thread.resize(s.threadSegments + 1);
    needle.resize(s.needleSegments + 1);
    advance(0);
    prevA = posA;
    prevB = posB;
    prevNeedle = needle;
    movedA.clear();
    movedB.clear();
}

void Scene::advance(int k)
{
    const double t = k * dt;
    prevA.swap(posA);
    prevB.swap(posB);
    prevNeedle.swap(needle);
    if (frames_) {
        const RecordedFrame& f = (*frames_)[std::min<std::size_t>(std::size_t(k), frames_->size() - 1)];
        lead = f.lead;
        auto take = [](const std::vector<Vec3>& src, std::vector<Vec3>& pos, const std::vector<Vec3>& prev,
                       std::vector<std::int32_t>& moved) {
            pos = src;
            moved.clear();
            for (std::size_t i = 0; i < pos.size(); ++i)
                if (prev.size() == pos.size() && pos[i] != prev[i]) moved.push_back(static_cast<std::int32_t>(i));
        };
        take(f.a, posA, prevA, movedA);
        take(f.b, posB, prevB, movedB);
        thread = f.thread;
        needle = f.needle;
        // Both hands as forceps: the benchmark's engines share one tool mesh.
        const simcore::ToolDef def = simcore::defaultForcepsDef();
        for (int h = 0; h < 2; ++h) {
            forceps[h].clear();
            for (const auto& part : simcore::toolParts(def, f.jaw[h]))
                for (const Vec3& v : part.vertices) forceps[h].push_back(simcore::toSceneFrame(f.pose[h], v));
            tip[h] = f.pose[h].position_mm;
        }
        return;
    }

    // Vessels: compact-support fields, so that only the region a quasi-static
    // solver would move changes.
    const Vec3 grabCentre(-cutX - 0.15, 0, 0.5 - 0.0625);
    const Vec3 grab = grabDisplacement(t);
    const Vec3 holeB(cutX + 0.2, 0, 0.5 - 0.0625);
    const Vec3 tug = Vec3(0.01, 0, 0.04) * (0.5 - 0.5 * std::cos(2 * pi * 5 * t));
    auto field = [](const std::vector<Vec3>& rest, std::vector<Vec3>& pos, const std::vector<Vec3>& prev,
                    std::vector<std::int32_t>& moved, const Vec3& centre, double R, const Vec3& disp) {
        pos.resize(rest.size());
        moved.clear();
        for (std::size_t i = 0; i < rest.size(); ++i) {
            const double w = bump(rest[i], centre, R);
            pos[i] = w > 0 ? Vec3(rest[i] + w * disp) : rest[i];
            if (prev.size() == pos.size() && pos[i] != prev[i]) moved.push_back(static_cast<std::int32_t>(i));
        }
    };
    field(restA, posA, prevA, movedA, grabCentre, 1.2, grab);
    field(restB, posB, prevB, movedB, holeB, 0.8, tug);

    // Thread: slides along its path, pulled through the stitches.
    const int n = size.threadSegments + 1;
    const double s0 = 1.9 + pullSpeed * t;
    for (int i = 0; i < n; ++i) thread[i] = pathPoint(s0 + i * threadH);

    // Needle: a 3/8 circle of radius 1.75 mm in the plane x = -0.7, its tip swinging
    // through the top wall of vessel a (peak tip speed ~90 mm/s).
    const double R = 1.75;
    const Vec3 c{-0.7, 0.2, 2.0};
    needle.resize(size.needleSegments + 1);
    const double tipAngle = -pi / 2 - 0.35 + 0.8 * std::sin(2 * pi * 10.0 * t);
    for (int i = 0; i <= size.needleSegments; ++i) {
        const double ang = tipAngle + (3 * pi / 4) * i / size.needleSegments;
        needle[i] = c + R * Vec3(0, std::cos(ang), std::sin(ang));
    }

    // Forceps 0: its closed tips pinch the wall at the grab centre (jaws about the
    // wall's thickness apart at the tip) and follow it; after the release it opens
    // and withdraws upwards at 20 mm/s.
    const simcore::ToolDef def = simcore::defaultForcepsDef();
    std::array<simcore::Pose, 2> pose;
    std::array<double, 2> opening;
    pose[0].orientation = frame(Vec3(-1, 0, -0.5), Vec3(0, 0, 1));
    pose[0].position_mm = grabCentre + grab;
    opening[0] = 0.08;
    if (t > 0.09) {
        pose[0].position_mm = grabCentre + Vec3(0, 0, 20.0 * (t - 0.09));
        opening[0] = 0.5;
    }
    // Forceps 1: holds thread node holdNode across its jaws, just behind the tips.
    const Vec3 along = (thread[holdNode + 1] - thread[holdNode - 1]).normalized();
    const Vec3 x = (Vec3(0.3, 0, -1) - Vec3(0.3, 0, -1).dot(along) * along).normalized();
    pose[1].orientation = frame(x, x.cross(along));
    pose[1].position_mm = thread[holdNode] + tipBack * x;
    opening[1] = 0.002;
    for (int f = 0; f < 2; ++f) {
        forceps[f].clear();
        for (const auto& part : simcore::toolParts(def, opening[f]))
            for (const Vec3& v : part.vertices) forceps[f].push_back(simcore::toSceneFrame(pose[f], v));
        tip[f] = pose[f].position_mm;
    }
}

}  // namespace microsim::bench::collision
