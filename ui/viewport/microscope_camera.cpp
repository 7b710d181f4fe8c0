#include "microscope_camera.h"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace ui {

void MicroscopeCamera::setMagnification(double m)
{
    view.magnification = std::clamp(m, kMinMagnification, kMaxMagnification);
}

void MicroscopeCamera::orbit(double dAzimuth_deg, double dElevation_deg)
{
    view.azimuth_deg = std::fmod(view.azimuth_deg + dAzimuth_deg, 360.0);
    // Never below 20° (the microscope cannot look from under the table) nor past vertical.
    view.elevation_deg = std::clamp(view.elevation_deg + dElevation_deg, 20.0, 90.0);
}

void MicroscopeCamera::panByField(double dxFraction, double dyFraction)
{
    const float f = float(fieldOfView_mm());
    // Pan in the horizontal plane so the focal plane stays on the tissue.
    QVector3D r = right(), u = up();
    r.setZ(0);
    u.setZ(0);
    if (u.lengthSquared() > 1e-6f) u.normalize();
    view.focus_mm += r.normalized() * float(dxFraction) * f + u * float(dyFraction) * f;
}

QVector3D MicroscopeCamera::forward() const
{
    const double az = qDegreesToRadians(view.azimuth_deg), el = qDegreesToRadians(view.elevation_deg);
    // From the focus to the eye: up by the elevation, back (−image up) by its cosine.
    const QVector3D back(float(std::sin(az) * std::cos(el)), float(-std::cos(az) * std::cos(el)), float(std::sin(el)));
    return -back;
}

QVector3D MicroscopeCamera::right() const
{
    const double az = qDegreesToRadians(view.azimuth_deg);
    return QVector3D(float(std::cos(az)), float(std::sin(az)), 0.f);
}

QVector3D MicroscopeCamera::up() const { return QVector3D::crossProduct(right(), forward()).normalized(); }

QVector3D MicroscopeCamera::eyePosition(Eye eye) const
{
    const QVector3D centre = view.focus_mm - forward() * float(kWorkingDistance_mm);
    const float side = eye == Eye::Left ? -1.f : eye == Eye::Right ? 1.f : 0.f;
    return centre + right() * (side * 0.5f * float(stereo.eyeSeparation_mm));
}

QMatrix4x4 MicroscopeCamera::viewMatrix(Eye eye) const
{
    // Parallel optical axes (no toe-in): convergence comes from the frustum shift.
    const QVector3D eyePos = eyePosition(eye);
    QMatrix4x4 m;
    m.lookAt(eyePos, eyePos + forward(), up());
    return m;
}

QMatrix4x4 MicroscopeCamera::projectionMatrix(Eye eye, float aspect) const
{
    const double halfShort = 0.5 * fieldOfView_mm() / kWorkingDistance_mm * kNear_mm;  // at the near plane
    const double halfH = aspect >= 1.f ? halfShort : halfShort / aspect;
    const double halfW = halfH * aspect;
    const double side = eye == Eye::Left ? -1.0 : eye == Eye::Right ? 1.0 : 0.0;
    // Shift the window towards the other eye so both frusta share the rectangle at
    // the convergence distance: zero disparity there, crossed in front, uncrossed behind.
    const double shift = -side * 0.5 * stereo.eyeSeparation_mm * kNear_mm / stereo.convergence_mm;
    QMatrix4x4 p;
    p.frustum(float(-halfW + shift), float(halfW + shift), float(-halfH), float(halfH), kNear_mm, kFar_mm);
    return p;
}

}  // namespace ui
