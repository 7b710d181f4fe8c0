#pragma once
// Shapes and deformations shared by the collision tests: a vessel, a suture
// polyline and forceps jaws (tapered boxes), randomly deformed with a fixed seed.
#include <simcore/collision/primitives.h>
#include <simcore/tissue/vessel_builder.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace collision_fixtures {

using simcore::Vec3;

struct Mesh {
    std::vector<Vec3> rest;
    std::vector<std::array<std::int32_t, 3>> triangles;
};

// A forceps jaw: a box tapering from w0 x h0 at x = 0 to w1 x h1 at x = length,
// cut into `sections` rings of 4 nodes; counter-clockwise from outside.
inline Mesh jawMesh(double length, double w0, double h0, double w1, double h1, int sections)
{
    Mesh m;
    for (int s = 0; s <= sections; ++s) {
        const double f = double(s) / sections, x = f * length;
        const double w = 0.5 * (w0 + f * (w1 - w0)), h = 0.5 * (h0 + f * (h1 - h0));
        m.rest.push_back({x, -w, -h});
        m.rest.push_back({x, w, -h});
        m.rest.push_back({x, w, h});
        m.rest.push_back({x, -w, h});
    }
    for (int s = 0; s < sections; ++s)
        for (int k = 0; k < 4; ++k) {
            const int a = 4 * s + k, b = 4 * s + (k + 1) % 4, c = a + 4, d = b + 4;
            m.triangles.push_back({a, b, d});
            m.triangles.push_back({a, d, c});
        }
    m.triangles.push_back({0, 2, 1});
    m.triangles.push_back({0, 3, 2});
    const int e = 4 * sections;
    m.triangles.push_back({e, e + 1, e + 2});
    m.triangles.push_back({e, e + 2, e + 3});
    return m;
}

// Two jaws of a forceps opened by `opening` (rad), tip at the origin pointing along -x.
inline Mesh forcepsMesh(int sections, double opening)
{
    Mesh out;
    for (int side = 0; side < 2; ++side) {
        const Mesh j = jawMesh(4.0, 0.3, 0.25, 0.08, 0.06, sections);
        const double ang = (side == 0 ? 1 : -1) * 0.5 * opening;
        const Eigen::AngleAxisd rot(std::numbers::pi + ang, Vec3::UnitZ());
        const int base = static_cast<int>(out.rest.size());
        for (const auto& p : j.rest) out.rest.push_back(rot * (p + Vec3(0, 0, side == 0 ? 0.04 : -0.04)));
        for (const auto& t : j.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
    return out;
}

// A smooth random field: a few Gaussian "grabs" plus a sinusoidal wave, amplitude in mm.
struct Field {
    struct Grab {
        Vec3 centre, shift;
        double width;
    };
    std::vector<Grab> grabs;
    Vec3 waveK, waveAmp;
    double phase = 0;

    Vec3 operator()(const Vec3& x) const
    {
        Vec3 d = waveAmp * std::sin(waveK.dot(x) + phase);
        for (const auto& g : grabs) d += g.shift * std::exp(-(x - g.centre).squaredNorm() / (g.width * g.width));
        return d;
    }
};

inline Field randomField(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi, double amplitude)
{
    std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
    Field f;
    const int n = 1 + static_cast<int>(u(rng) * 3);
    for (int i = 0; i < n; ++i) {
        Vec3 c;
        for (int k = 0; k < 3; ++k) c[k] = lo[k] + u(rng) * (hi[k] - lo[k]);
        f.grabs.push_back({c, amplitude * Vec3(s(rng), s(rng), s(rng)), 0.3 + 1.5 * u(rng)});
    }
    f.waveK = Vec3(s(rng), s(rng), s(rng)) * 3.0;
    f.waveAmp = 0.3 * amplitude * Vec3(s(rng), s(rng), s(rng));
    f.phase = 6.3 * u(rng);
    return f;
}

inline std::vector<Vec3> deform(const std::vector<Vec3>& rest, const Field& f, std::mt19937_64& rng, double noise)
{
    std::normal_distribution<double> n(0, noise);
    std::vector<Vec3> out(rest.size());
    for (std::size_t i = 0; i < rest.size(); ++i) out[i] = rest[i] + f(rest[i]) + Vec3(n(rng), n(rng), n(rng));
    return out;
}

// A suture: a random smooth space curve of `nodes` nodes through the box, long enough
// to fold across itself.
inline std::vector<Vec3> randomSuture(std::mt19937_64& rng, int nodes, const Vec3& start, double segment)
{
    std::normal_distribution<double> n(0, 1);
    std::vector<Vec3> out{start};
    Vec3 dir = Vec3(n(rng), n(rng), n(rng)).normalized();
    for (int i = 1; i < nodes; ++i) {
        dir = (dir + 0.6 * Vec3(n(rng), n(rng), n(rng))).normalized();
        // pull back towards the start so the thread stays in the scene and crosses itself
        dir = (dir - 0.15 * (out.back() - start)).normalized();
        out.push_back(out.back() + segment * dir);
    }
    return out;
}

inline Vec3 randomIn(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi)
{
    std::uniform_real_distribution<double> u(0, 1);
    return {lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()), lo.z() + u(rng) * (hi.z() - lo.z())};
}

}  // namespace collision_fixtures
