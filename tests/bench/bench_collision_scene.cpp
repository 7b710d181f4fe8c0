#include "bench_collision_scene.h"

#include <simcore/tissue/vessel_builder.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace microsim::bench::collision {

namespace {

constexpr double pi = std::numbers::pi;

// A tapered jaw: rings of 4 nodes from w0 x h0 at x = 0 to w1 x h1 at x = length.
void addJaw(std::vector<Vec3>& nodes, std::vector<Tri>& tris, int sections, double zOffset)
{
    const int base = static_cast<int>(nodes.size());
    const double length = 4.0, w0 = 0.08, h0 = 0.06, w1 = 0.3, h1 = 0.25;
    for (int s = 0; s <= sections; ++s) {
        const double f = double(s) / sections, x = f * length;
        const double w = 0.5 * (w0 + f * (w1 - w0)), h = 0.5 * (h0 + f * (h1 - h0));
        nodes.push_back({x, -w, zOffset - h});
        nodes.push_back({x, w, zOffset - h});
        nodes.push_back({x, w, zOffset + h});
        nodes.push_back({x, -w, zOffset + h});
    }
    for (int s = 0; s < sections; ++s)
        for (int k = 0; k < 4; ++k) {
            const int a = base + 4 * s + k, b = base + 4 * s + (k + 1) % 4;
            tris.push_back({a, b, b + 4});
            tris.push_back({a, b + 4, a + 4});
        }
    const int e = base + 4 * sections;
    tris.push_back({base, base + 2, base + 1});
    tris.push_back({base, base + 3, base + 2});
    tris.push_back({e, e + 1, e + 2});
    tris.push_back({e, e + 2, e + 3});
}

// Grab-like field: a Gaussian bump of displacement around a grab point that moves
// on a small loop, faded to zero at the clamp (x = clampX).
Vec3 grab(const Vec3& x, const Vec3& centre, const Vec3& shift, double clampX, double sign)
{
    const double w = std::exp(-(x - centre).squaredNorm() / (0.8 * 0.8));
    const double ramp = std::clamp(sign * (x.x() - clampX) / 1.5, 0.0, 1.0);
    return (w * ramp) * shift;
}

}  // namespace

Scene::Scene(const SceneSize& s) : size(s)
{
    simcore::VesselDef d;
    d.rings = s.rings;
    d.nodesPerRing = s.nodesPerRing;
    d.length_mm = 6.0;
    d.origin = {-6.05, 0, 0};  // cut end at x = -0.05
    const auto a = simcore::buildVessel(d);
    d.origin = {6.05, 0, 0};
    d.axis = {-1, 0, 0};
    const auto b = simcore::buildVessel(d);
    vesselTriangles = a.mesh.triangles;
    restA = a.mesh.restPositions;
    restB = b.mesh.restPositions;
    posA = prevA = restA;
    posB = prevB = restB;
    addJaw(forcepsRest, forcepsTriangles, s.jawSections, 0.04);
    addJaw(forcepsRest, forcepsTriangles, s.jawSections, -0.04);
    thread.resize(s.threadSegments + 1);
    needle.resize(s.needleSegments + 1);
    advance(0);
    prevA = posA;
    prevB = posB;
    prevNeedle = needle;
}

void Scene::advance(int k)
{
    const double t = k * dt;
    prevA.swap(posA);
    prevB.swap(posB);
    prevNeedle.swap(needle);

    // Vessels: each end grabbed near its cut end and pulled around a 0.3 mm loop at 2 Hz.
    const double w = 2 * pi * 2.0;
    const Vec3 shiftA = 0.3 * Vec3(0.3 * std::sin(w * t), std::sin(w * t), 0.5 * std::cos(w * t) - 0.5);
    const Vec3 shiftB = 0.3 * Vec3(-0.3 * std::sin(w * t), -std::cos(w * t), 0.5 * std::sin(w * t));
    posA.resize(restA.size());
    posB.resize(restB.size());
    for (std::size_t i = 0; i < restA.size(); ++i) posA[i] = restA[i] + grab(restA[i], {-0.6, 0, 0.5}, shiftA, -6.05, 1);
    for (std::size_t i = 0; i < restB.size(); ++i) posB[i] = restB[i] + grab(restB[i], {0.6, 0, 0.5}, shiftB, 6.05, -1);

    // Thread: out along x spiralling around the vessels' walls (radius 0.4-0.6 mm,
    // so it passes in and out of the wall), back with the opposite hand, crossing itself.
    const int n = size.threadSegments + 1;
    const double phase = 2 * pi * 1.5 * t;
    for (int i = 0; i < n; ++i) {
        const double u = double(i) / (n - 1);
        const bool back = u > 0.5;
        const double v = back ? 2 * (1 - u) : 2 * u;  // 0 -> 1 -> 0
        const double x = -1.6 + 3.2 * v + (back ? 0.05 : 0.0);
        const double ang = (back ? -1 : 1) * 2 * pi * 3 * v + phase;
        const double rho = 0.5 + 0.1 * std::sin(2 * pi * 7 * v + 3 * phase);
        thread[i] = {x, rho * std::cos(ang), rho * std::sin(ang)};
    }

    // Needle: a 3/8 circle of radius 1.75 mm in the plane x = -0.5, its tip swinging
    // through the top wall of vessel a (peak tip speed ~90 mm/s).
    const double R = 1.75;
    const Vec3 c{-0.5, 0.2, 2.0};
    needle.resize(size.needleSegments + 1);
    const double tipAngle = -pi / 2 - 0.35 + 0.8 * std::sin(2 * pi * 10.0 * t);
    for (int i = 0; i <= size.needleSegments; ++i) {
        const double a = tipAngle + (3 * pi / 4) * i / size.needleSegments;
        needle[i] = c + R * Vec3(0, std::cos(a), std::sin(a));
    }

    // Forceps: jaws pointing down at 40 degrees, tips bobbing 0.15 mm into and out of the tops.
    for (int f = 0; f < 2; ++f) {
        const double sgn = f == 0 ? -1 : 1;
        tip[f] = {sgn * 0.9, sgn * 0.15, 0.45 + 0.15 * std::sin(2 * pi * 3.0 * t + f)};
        const Eigen::Matrix3d rot = (Eigen::AngleAxisd(f == 0 ? pi : 0.0, Vec3::UnitZ())
                                     * Eigen::AngleAxisd(-0.7, Vec3::UnitY())).toRotationMatrix();
        forceps[f].resize(forcepsRest.size());
        for (std::size_t i = 0; i < forcepsRest.size(); ++i) forceps[f][i] = tip[f] + rot * forcepsRest[i];
    }
}

}  // namespace microsim::bench::collision
