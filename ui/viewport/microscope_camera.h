#pragma once
// The operating microscope as a camera: a fixed working distance above a focus
// point, zoom as magnification, orbit as azimuth and elevation, and two eyes
// with parallel axes and off-axis (asymmetric) frusta that meet at the
// convergence distance. Plain math on Qt's matrix types; no Qt3D.
#include <QMatrix4x4>
#include <QVector3D>

#include "stereo_mode.h"

namespace ui {

struct MicroscopeView {
    QVector3D focus_mm{0, 0, 0};   // point on the optical axis in the focal plane
    double magnification = 10.0;   // ×5..×25
    double azimuth_deg = 0.0;      // orbit about the vertical through the focus; 0: image up = +y
    double elevation_deg = 90.0;   // 90: looking straight down −z
};

struct StereoGeometry {
    double eyeSeparation_mm = 24.0;     // stereo base of the objective (typical: 22-25 mm)
    double convergence_mm = 200.0;      // distance from the eyes where disparity is zero
};

class MicroscopeCamera {
public:
    static constexpr double kMinMagnification = 5.0;
    static constexpr double kMaxMagnification = 25.0;
    static constexpr double kWorkingDistance_mm = 200.0;  // objective to focal plane
    // Field of view diameter at ×1 (short side of the image): the field at ×M is this / M.
    static constexpr double kFieldAtUnitMagnification_mm = 160.0;

    MicroscopeView view;
    StereoGeometry stereo;

    void setMagnification(double m);
    void orbit(double dAzimuth_deg, double dElevation_deg);
    // Moves the focus in the view plane by a fraction of the field (dx right, dy up).
    void panByField(double dxFraction, double dyFraction);

    double fieldOfView_mm() const { return kFieldAtUnitMagnification_mm / view.magnification; }
    QVector3D eyePosition(Eye eye) const;
    QVector3D right() const;    // image right, unit, scene frame
    QVector3D up() const;       // image up
    QVector3D forward() const;  // from the eyes to the focus
    QMatrix4x4 viewMatrix(Eye eye) const;
    // aspect = width / height of the viewport that eye is drawn into.
    QMatrix4x4 projectionMatrix(Eye eye, float aspect) const;

    static constexpr float kNear_mm = 20.f;
    static constexpr float kFar_mm = 1000.f;
};

}  // namespace ui
