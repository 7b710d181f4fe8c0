#pragma once
// Constructed thread geometries for the knot tests.
//
// A surgical throw is built as a horizontal twist of the two strands: the
// strands run along x around the line y = 0, z = z_k, turning by m half-turns
// (m = +-3: a single throw, +-5: a double throw; the sign is the handedness).
// With the stitch loop U joining the two lower endpoints below the first throw,
// each further throw sits on top of the last (its lower endpoints joined to the
// upper endpoints of the throw below) and the two tails leave the top throw to
// the left and right. Closed far outside, a throw of m half-turns is the (2, m)
// torus knot (trefoil, cinquefoil) and a stack of throws their connected sum.
#include <simcore/math/vec.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace knotgeo {

using simcore::Vec3;

inline void segmentTo(std::vector<Vec3>& out, const Vec3& to, double step)
{
    const Vec3 from = out.back();
    const int n = std::max(1, int(std::ceil((to - from).norm() / step)));
    for (int k = 1; k <= n; ++k) out.push_back(from + (to - from) * (double(k) / n));
}

struct Throw {
    int halfTurns;  // +-3 single, +-5 double
};

// The thread from the left tail end to the right tail end.
// gapZ: mm from each throw's axis to the next one's (0.16: throws clear of each
// other; a few diameters: pulled tight onto each other).
inline std::vector<Vec3> tieThrows(const std::vector<Throw>& throws, double loopDepth = 1.5, double rho = 0.012, double gapZ = 0.16)
{
    const double pitch = 0.1, fine = 0.004, coarse = 0.05;
    const int n = int(throws.size());
    std::vector<double> w(n), z(n);
    for (int k = 0; k < n; ++k) {
        w[k] = 0.5 * pitch * std::abs(throws[k].halfTurns);
        z[k] = k * gapZ;
    }
    // Strand positions in throw k at x: the strand that starts at the bottom (angle -pi/2) and the one at the top.
    auto strand = [&](int k, int which, double x) {
        const double m = throws[k].halfTurns;
        const double phi = -0.5 * std::numbers::pi + which * std::numbers::pi + std::numbers::pi * m * (x + w[k]) / (2 * w[k]);
        return Vec3(x, rho * std::cos(phi), z[k] + rho * std::sin(phi));
    };
    // Walk: left tail -> top throw's upper-left end, then alternately through
    // the throws down to the loop and back up on the other strands.
    // Endpoint naming per throw: SW = strand 0 at x=-w, NE = strand 0 at x=+w,
    // NW = strand 1 at x=-w, SE = strand 1 at x=+w (m odd).
    std::vector<Vec3> out;
    out.push_back(Vec3(-10.0, 0.0, z[n - 1] + 1.0));
    segmentTo(out, strand(n - 1, 1, -w[n - 1]) + Vec3(-0.3, 0, 0.05), coarse);
    segmentTo(out, strand(n - 1, 1, -w[n - 1]), fine);
    auto traverse = [&](int k, int which, bool leftToRight) {
        const int steps = int(std::ceil(2 * w[k] / fine));
        for (int s = 0; s <= steps; ++s) {
            const double t = double(s) / steps;
            const double x = leftToRight ? -w[k] + 2 * w[k] * t : w[k] - 2 * w[k] * t;
            const Vec3 p = strand(k, which, x);
            if ((p - out.back()).norm() > 1e-12) segmentTo(out, p, fine);
        }
    };
    // Going down: at throw k enter from the upper end reached so far.
    bool atLeft = true;  // entering throw n-1 at NW (strand 1, left)
    for (int k = n - 1; k >= 0; --k) {
        if (atLeft) {
            traverse(k, 1, true);  // NW -> SE
            atLeft = false;        // now at SE (lower right)
        } else {
            traverse(k, 0, false);  // NE -> SW
            atLeft = true;          // now at SW (lower left)
        }
        if (k > 0) {
            // down to throw k-1's upper end on the same side
            const Vec3 target = atLeft ? strand(k - 1, 1, -w[k - 1]) : strand(k - 1, 0, w[k - 1]);
            segmentTo(out, out.back() + Vec3(atLeft ? -0.03 : 0.03, 0, -0.02), fine);
            segmentTo(out, target + Vec3(atLeft ? -0.03 : 0.03, 0, 0.02), fine);
            segmentTo(out, target, fine);
        }
    }
    // The loop through the tissue, from the lower end we are at to the other lower end.
    const Vec3 sw = strand(0, 0, -w[0]), se = strand(0, 1, w[0]);
    const Vec3 from = atLeft ? sw : se, to = atLeft ? se : sw;
    const double side = atLeft ? -1.0 : 1.0;
    segmentTo(out, from + Vec3(side * 0.03, 0, -0.03), fine);
    segmentTo(out, Vec3(side * (w[0] + 0.2), 0, -loopDepth), coarse);
    segmentTo(out, Vec3(-side * (w[0] + 0.2), 0, -loopDepth), coarse);
    segmentTo(out, to + Vec3(-side * 0.03, 0, -0.03), coarse);
    segmentTo(out, to, fine);
    // Back up on the other strands.
    atLeft = !atLeft;
    for (int k = 0; k < n; ++k) {
        if (atLeft) {
            traverse(k, 0, true);  // SW -> NE
            atLeft = false;        // at NE (upper right)
        } else {
            traverse(k, 1, false);  // SE -> NW
            atLeft = true;          // at NW (upper left)
        }
        if (k + 1 < n) {
            const Vec3 target = atLeft ? strand(k + 1, 0, -w[k + 1]) : strand(k + 1, 1, w[k + 1]);
            segmentTo(out, out.back() + Vec3(atLeft ? -0.03 : 0.03, 0, 0.02), fine);
            segmentTo(out, target + Vec3(atLeft ? -0.03 : 0.03, 0, -0.02), fine);
            segmentTo(out, target, fine);
        }
    }
    segmentTo(out, out.back() + Vec3(0.3, 0, 0.05), coarse);
    segmentTo(out, Vec3(10.0, 0.0, z[n - 1] + 1.0), coarse);
    return out;
}

// Random rigid motion and sub-micrometre jitter, so no test sees a special pose.
inline std::vector<Vec3> randomPose(const std::vector<Vec3>& in, std::mt19937_64& rng)
{
    std::normal_distribution<double> g(0, 1);
    const simcore::Quat q = simcore::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
    const Vec3 t(g(rng), g(rng), g(rng));
    std::uniform_real_distribution<double> j(-5e-4, 5e-4);
    std::vector<Vec3> out;
    for (const auto& p : in) out.push_back(q * p + t + Vec3(j(rng), j(rng), j(rng)));
    return out;
}

inline Vec3 randomDirection(std::mt19937_64& rng)
{
    std::normal_distribution<double> g(0, 1);
    return Vec3(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace knotgeo
