#include <simcore/math/closest_points.h>
#include <simcore/math/primitive_distance.h>

#include <limits>

namespace simcore {

namespace {
void keepCloser(ClosestPair& best, const Vec3& onA, const Vec3& onB)
{
    const double d = (onA - onB).norm();
    if (d < best.distance) best = {onA, onB, d};
}
}  // namespace

ClosestPair closestSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c)
{
    if (const auto hit = intersectSegmentTriangle(p0, p1, a, b, c); hit.hit) return {hit.point, hit.point, 0.0};
    ClosestPair best;
    best.distance = std::numeric_limits<double>::infinity();
    const Vec3* tri[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
        const auto r = closestSegmentSegment(p0, p1, *tri[e], *tri[(e + 1) % 3]);
        keepCloser(best, r.onP, r.onQ);
    }
    keepCloser(best, p0, closestPointTriangle(p0, a, b, c).point);
    keepCloser(best, p1, closestPointTriangle(p1, a, b, c).point);
    return best;
}

ClosestPair closestTriangleTriangle(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                    const Vec3& b0, const Vec3& b1, const Vec3& b2)
{
    const Vec3* A[3] = {&a0, &a1, &a2};
    const Vec3* B[3] = {&b0, &b1, &b2};
    for (int e = 0; e < 3; ++e) {
        if (const auto h = intersectSegmentTriangle(*A[e], *A[(e + 1) % 3], b0, b1, b2); h.hit)
            return {h.point, h.point, 0.0};
        if (const auto h = intersectSegmentTriangle(*B[e], *B[(e + 1) % 3], a0, a1, a2); h.hit)
            return {h.point, h.point, 0.0};
    }
    ClosestPair best;
    best.distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const auto r = closestSegmentSegment(*A[i], *A[(i + 1) % 3], *B[j], *B[(j + 1) % 3]);
            keepCloser(best, r.onP, r.onQ);
        }
    for (int i = 0; i < 3; ++i) {
        keepCloser(best, *A[i], closestPointTriangle(*A[i], b0, b1, b2).point);
        keepCloser(best, closestPointTriangle(*B[i], a0, a1, a2).point, *B[i]);
    }
    return best;
}

}  // namespace simcore
