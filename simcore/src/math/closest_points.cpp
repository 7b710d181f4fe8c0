#include <simcore/math/closest_points.h>

#include <algorithm>
#include <cmath>

namespace simcore {

double closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0) return 0.0;
    return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

// Ericson, Real-Time Collision Detection (2005), §5.1.9, with the clamping done
// in an order that stays exact for parallel and degenerate segments.
SegmentSegmentResult closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    constexpr double eps = 1e-300;
    if (a <= eps && e <= eps) {
        s = t = 0;
    } else if (a <= eps) {
        s = 0;
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= eps) {
            t = 0;
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            // Parallel segments: any s works; take 0 and let t follow.
            s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            const double tnom = b * s + f;
            if (tnom < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (tnom > e) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            } else {
                t = tnom / e;
            }
        }
    }
    SegmentSegmentResult out;
    out.s = s;
    out.t = t;
    out.onP = p0 + s * d1;
    out.onQ = q0 + t * d2;
    out.distance = (out.onP - out.onQ).norm();
    return out;
}

// Ericson §5.1.5: Voronoi regions of the triangle's vertices, edges and face.
PointTriangleResult closestPointTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    PointTriangleResult out;
    auto done = [&](const Vec3& bary) {
        out.barycentric = bary;
        out.point = bary.x() * a + bary.y() * b + bary.z() * c;
        out.distance = (p - out.point).norm();
        return out;
    };
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return done({1, 0, 0});
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return done({0, 1, 0});
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return done({1 - v, v, 0});
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return done({0, 0, 1});
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return done({1 - w, 0, w});
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return done({0, 1 - w, w});
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) {
        // Degenerate (zero-area) triangle: fall back to the closest of its edges.
        const double tab = closestOnSegment(p, a, b), tbc = closestOnSegment(p, b, c), tca = closestOnSegment(p, c, a);
        const Vec3 cab{1 - tab, tab, 0}, cbc{0, 1 - tbc, tbc}, cca{tca, 0, 1 - tca};
        auto dist = [&](const Vec3& w) { return (p - (w.x() * a + w.y() * b + w.z() * c)).squaredNorm(); };
        Vec3 best = cab;
        if (dist(cbc) < dist(best)) best = cbc;
        if (dist(cca) < dist(best)) best = cca;
        return done(best);
    }
    const double v = vb / sum, w = vc / sum;
    return done({1 - v - w, v, w});
}

SegmentTriangleHit intersectSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c)
{
    SegmentTriangleHit out;
    const Vec3 dir = p1 - p0;
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 pv = dir.cross(e2);
    const double det = e1.dot(pv);
    const double scale = dir.norm() * e1.norm() * e2.norm();
    if (!(std::abs(det) > 1e-14 * scale)) return out;  // parallel or degenerate
    const double inv = 1.0 / det;
    const Vec3 tv = p0 - a;
    const double u = tv.dot(pv) * inv;
    if (u < 0 || u > 1) return out;
    const Vec3 qv = tv.cross(e1);
    const double v = dir.dot(qv) * inv;
    if (v < 0 || u + v > 1) return out;
    const double t = e2.dot(qv) * inv;
    if (t < 0 || t > 1) return out;
    out.hit = true;
    out.t = t;
    out.barycentric = {1 - u - v, u, v};
    out.point = p0 + t * dir;
    out.frontFace = dir.dot(e1.cross(e2)) < 0;
    return out;
}

}  // namespace simcore
