#include "tube_geometry.h"

#include <QVector3D>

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
