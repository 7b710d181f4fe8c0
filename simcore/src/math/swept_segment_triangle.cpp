#include <simcore/math/closest_points.h>
#include <simcore/math/swept_segment_triangle.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace simcore {

namespace {

// Coefficients c0 + c1 t + c2 t^2 + c3 t^3 of ((x1-x0) x (x2-x0)) . (x3-x0) for
// points x_i + t v_i.
std::array<double, 4> coplanarityCubic(const Vec3 x[4], const Vec3 v[4])
{
    const Vec3 A0 = x[1] - x[0], A1 = v[1] - v[0];
    const Vec3 B0 = x[2] - x[0], B1 = v[2] - v[0];
    const Vec3 C0 = x[3] - x[0], C1 = v[3] - v[0];
    const Vec3 n0 = A0.cross(B0), n1 = A0.cross(B1) + A1.cross(B0), n2 = A1.cross(B1);
    return {n0.dot(C0), n0.dot(C1) + n1.dot(C0), n1.dot(C1) + n2.dot(C0), n2.dot(C1)};
}

double evalCubic(const std::array<double, 4>& c, double t) { return ((c[3] * t + c[2]) * t + c[1]) * t + c[0]; }

// Roots of the cubic in [0, 1], ascending. The interval is cut at the derivative's
// roots into monotone pieces, each bisected to the last bit: slow but never
// misses a sign change and never needs a starting guess.
int cubicRoots01(const std::array<double, 4>& c, double roots[3])
{
    double cuts[4] = {0, 0, 0, 0};
    int nc = 0;
    cuts[nc++] = 0.0;
    // derivative 3c3 t^2 + 2c2 t + c1
    const double qa = 3 * c[3], qb = 2 * c[2], qc = c[1];
    double ex[2];
    int ne = 0;
    if (std::abs(qa) > 1e-300) {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc >= 0) {
            const double sq = std::sqrt(disc);
            const double q = -0.5 * (qb + (qb >= 0 ? sq : -sq));
            if (q != 0) {
                ex[ne++] = q / qa;
                ex[ne++] = qc / q;
            } else {
                ex[ne++] = 0.0;
            }
        }
    } else if (std::abs(qb) > 1e-300) {
        ex[ne++] = -qc / qb;
    }
    if (ne == 2 && ex[0] > ex[1]) std::swap(ex[0], ex[1]);
    for (int i = 0; i < ne; ++i)
        if (ex[i] > 0 && ex[i] < 1) cuts[nc++] = ex[i];
    int n = 0;
    auto add = [&](double r) {
        if (n == 0 || r > roots[n - 1]) roots[n++] = r;
    };
    const double scale = std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]);
    const double zeroTol = 1e-14 * scale;
    for (int i = 0; i < nc; ++i) {
        double lo = cuts[i], hi = i + 1 < nc ? cuts[i + 1] : 1.0;
        double flo = evalCubic(c, lo), fhi = evalCubic(c, hi);
        if (std::abs(flo) <= zeroTol) { add(lo); continue; }
        if (std::abs(fhi) <= zeroTol) { if (i + 1 == nc) add(hi); continue; }
        if ((flo < 0) == (fhi < 0)) continue;
        for (int it = 0; it < 80 && hi - lo > 1e-16; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double fm = evalCubic(c, mid);
            if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
            else hi = mid;
        }
        add(0.5 * (lo + hi));
    }
    return n;
}

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }

}  // namespace

SweptSegmentTriangleHit sweptSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                             const Vec3& a, const Vec3& b, const Vec3& c,
                                             const Vec3& d, const Vec3& e, const Vec3& f)
{
    SweptSegmentTriangleHit out;
    const Vec3 vp0 = q0 - p0, vp1 = q1 - p1, va = d - a, vb = e - b, vc = f - c;
    // Features meet when their distance at a coplanarity root is below this: the
    // root is exact to ~1e-16 of the step, the tolerance covers rounding in the
    // distance itself for millimetre-sized geometry.
    const double size = (p1 - p0).norm() + (b - a).norm() + (c - a).norm() + vp0.norm() + vp1.norm() + va.norm()
        + vb.norm() + vc.norm();
    const double tol = 1e-10 * (1.0 + size);

    double best = 2.0;
    double bestS = 0;
    Vec3 bestBary = Vec3::Zero();

    if (const auto h = intersectSegmentTriangle(p0, p1, a, b, c); h.hit) {
        best = 0.0;
        bestS = h.t;
        bestBary = h.barycentric;
    }

    const Vec3 sx[2] = {p0, p1}, sv[2] = {vp0, vp1};
    const Vec3 tx[3] = {a, b, c}, tv[3] = {va, vb, vc};
    double roots[3];
    // Vertex–face: a segment end point passes through the triangle.
    for (int k = 0; k < 2 && best > 0; ++k) {
        const Vec3 x[4] = {tx[0], tx[1], tx[2], sx[k]};
        const Vec3 v[4] = {tv[0], tv[1], tv[2], sv[k]};
        const int n = cubicRoots01(coplanarityCubic(x, v), roots);
        for (int i = 0; i < n && roots[i] < best; ++i) {
            const double t = roots[i];
            const Vec3 P = sx[k] + t * sv[k];
            const auto r = closestPointTriangle(P, a + t * va, b + t * vb, c + t * vc);
            if (r.distance <= tol) {
                best = t;
                bestS = k;
                bestBary = r.barycentric;
                break;
            }
        }
    }
    // Edge–edge: the segment passes over one of the triangle's edges.
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        const Vec3 x[4] = {p0, p1, tx[k], tx[k1]};
        const Vec3 v[4] = {vp0, vp1, tv[k], tv[k1]};
        const int n = cubicRoots01(coplanarityCubic(x, v), roots);
        for (int i = 0; i < n && roots[i] < best; ++i) {
            const double t = roots[i];
            const auto r = closestSegmentSegment(p0 + t * vp0, p1 + t * vp1, tx[k] + t * tv[k], tx[k1] + t * tv[k1]);
            if (r.distance <= tol) {
                best = t;
                bestS = r.s;
                bestBary = Vec3::Zero();
                bestBary[k] = 1 - r.t;
                bestBary[k1] = r.t;
                break;
            }
        }
    }
    if (best > 1.0) return out;
    out.hit = true;
    out.toi = best;
    out.s = bestS;
    out.barycentric = bestBary;
    out.point = lerp(lerp(p0, q0, best), lerp(p1, q1, best), bestS);
    const Vec3 A = lerp(a, d, best), B = lerp(b, e, best), C = lerp(c, f, best);
    const Vec3 normal = (B - A).cross(C - A);
    const Vec3 segVel = (1 - bestS) * vp0 + bestS * vp1;
    const Vec3 triVel = bestBary.x() * va + bestBary.y() * vb + bestBary.z() * vc;
    Vec3 rel = segVel - triVel;
    // A segment resting across the triangle at t = 0 has no approach velocity:
    // its direction tells which side it points into.
    if (rel.squaredNorm() == 0.0) rel = p1 - p0;
    out.entering = rel.dot(normal) < 0;
    return out;
}

}  // namespace simcore
