#include "tube_geometry.h"

#include <QVector3D>

#include <algorithm>
#include <cmath>

namespace ui::viewport {

TubeGeometry buildTube(const std::vector<float>& points, float radius_mm, int sides)
{
    TubeGeometry g;
    const std::size_t n = points.size() / 3;
    if (n < 2 || sides < 3) return g;
    auto at = [&](std::size_t i) { return QVector3D(points[3 * i], points[3 * i + 1], points[3 * i + 2]); };
    auto tangent = [&](std::size_t i) {
        const QVector3D d = at(std::min(i + 1, n - 1)) - at(i == 0 ? 0 : i - 1);
        return d.lengthSquared() > 1e-20f ? d.normalized() : QVector3D(1, 0, 0);
    };
    QVector3D t = tangent(0);
    QVector3D normal = QVector3D::crossProduct(t, std::abs(t.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0)).normalized();
    g.positions.reserve(n * std::size_t(sides) * 3);
    for (std::size_t i = 0; i < n; ++i) {
        const QVector3D ti = tangent(i);
        // Parallel transport: remove the new tangent's component from the last normal.
        normal = (normal - ti * QVector3D::dotProduct(normal, ti));
        if (normal.lengthSquared() < 1e-12f)
            normal = QVector3D::crossProduct(ti, std::abs(ti.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0));
        normal.normalize();
        const QVector3D binormal = QVector3D::crossProduct(ti, normal);
        const QVector3D c = at(i);
        for (int k = 0; k < sides; ++k) {
            const float phi = 2.f * float(M_PI) * float(k) / float(sides);
            const QVector3D p = c + radius_mm * (std::cos(phi) * normal + std::sin(phi) * binormal);
            g.positions.insert(g.positions.end(), {p.x(), p.y(), p.z()});
        }
    }
    const auto s = std::uint32_t(sides);
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
        for (std::uint32_t k = 0; k < s; ++k) {
            const std::uint32_t a = i * s + k, b = i * s + (k + 1) % s, c = a + s, d = b + s;
            g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
        }
    }
    return g;
}

std::vector<float> simplifyPolyline(const std::vector<float>& points, float tolerance_mm, int maxSpan)
{
    const std::size_t n = points.size() / 3;
    if (n < 3 || maxSpan < 2) return points;
    auto at = [&](std::size_t i) { return QVector3D(points[3 * i], points[3 * i + 1], points[3 * i + 2]); };
    // Whether every vertex strictly between a and b lies within the tolerance of segment a-b.
    auto fits = [&](std::size_t a, std::size_t b) {
        const QVector3D pa = at(a), ab = at(b) - pa;
        const float len2 = ab.lengthSquared();
        for (std::size_t k = a + 1; k < b; ++k) {
            const QVector3D ak = at(k) - pa;
            const float t = len2 > 0.f ? std::clamp(QVector3D::dotProduct(ak, ab) / len2, 0.f, 1.f) : 0.f;
            if ((ak - t * ab).lengthSquared() > tolerance_mm * tolerance_mm) return false;
        }
        return true;
    };
    std::vector<float> out;
    out.reserve(points.size());
    std::size_t a = 0;
    out.insert(out.end(), {points[0], points[1], points[2]});
    while (a + 1 < n) {
        std::size_t b = a + 1;  // the furthest vertex the chord from a may reach
        while (b + 1 < n && b + 1 - a <= std::size_t(maxSpan) && fits(a, b + 1)) ++b;
        out.insert(out.end(), {points[3 * b], points[3 * b + 1], points[3 * b + 2]});
        a = b;
    }
    return out;
}

std::vector<float> arcPoints(double radius_mm, double arc_rad, int segments)
{
    std::vector<float> p;
    for (int i = 0; i <= segments; ++i) {
        const double a = arc_rad * i / segments;
        p.insert(p.end(), {float(radius_mm * std::cos(a)), float(radius_mm * std::sin(a)), 0.f});
    }
    return p;
}

}  // namespace ui::viewport
