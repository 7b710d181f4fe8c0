#pragma once
// The 3D view of the simulation under a virtual operating microscope. A plain
// QWidget facade: no Qt3D type crosses this header, so the rest of the ui never
// depends on Qt3D (deprecated upstream from Qt 6.8) and the renderer can be
// replaced behind it.
//
// Frame pacing: the widget redraws as fast as the screen allows and, once per
// displayed frame, asks its SnapshotSource for the newest snapshot. It never
// waits for the simulation; a frame counts as "new" for the fps report only if
// it showed a snapshot id not shown before.
#include "frame_stats.h"
#include "instrument_command.h"
#include "microscope_camera.h"
#include "stereo_mode.h"

#include <simcore/math/vec.h>
#include <simcore/runtime/render_snapshot.h>

#include <QImage>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <optional>

namespace ui {

class InstrumentInput;
class SnapshotSource;

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(QWidget* parent = nullptr);
    ~ViewportWidget() override;

    // Draws this snapshot from the next frame on. Vessel and thread vertices are
    // uploaded when they change; index buffers only when a topology revision
    // changes; instruments move by their transforms (parts uploaded once).
    void showSnapshot(const simcore::RenderSnapshot& snapshot);
    // Polled once per displayed frame (not owned; nullptr: only showSnapshot).
    void setSnapshotSource(SnapshotSource* source);
    const simcore::RenderSnapshot& shownSnapshot() const;

    // Microscope camera.
    void setView(const MicroscopeView& view);
    MicroscopeView view() const;
    // The view resetView() returns to (e.g. a lesson's); unset: framing the vessels.
    void setDefaultView(const std::optional<MicroscopeView>& view);
    void resetView();
    void setMagnification(double m);  // clamped to ×5..×25
    void orbit(double dAzimuth_deg, double dElevation_deg);

    // Stereo.
    void setStereoMode(StereoMode mode);  // QuadBuffer falls back to Mono (see stereoFallback)
    StereoMode stereoMode() const;        // the mode actually drawn
    void setEyeSeparation(double mm);
    void setConvergenceDistance(double mm);
    StereoGeometry stereoGeometry() const;
    // Whether the platform can create an OpenGL context with left/right buffers.
    static bool stereoBuffersAvailable();

    // Where a scene point (mm) lands in the rendered image of that eye, in pixels
    // of the capture (origin top left). Side-by-side: in that eye's half.
    QPointF projectToPixel(const simcore::Vec3& p, Eye eye = Eye::Centre) const;

    // Asks the renderer for the next frame; `captured` fires with it.
    void requestCapture();

    InstrumentInput* instrumentInput() const;
    FpsReport fpsReport() const;
    double displayFps() const;
    double snapshotFps() const;
    void resetFrameStats();
    // Qt3D nodes in the scene and the frame graph: stable while nothing is added.
    int sceneNodeCount() const;

    // Vessels built as ring tubes are drawn from a subset of their rings and with
    // only the visible depth of their lumen (vessel_lod.h); off: the physics mesh as
    // given. On by default; MICROSIM_VIEWPORT_LOD=0 starts with it off (comparisons).
    void setReducedVesselMesh(bool reduced);
    bool reducedVesselMesh() const;
    // Triangles of the vessels' shaded surfaces now drawn (lumen plugs included).
    int vesselTriangleCount() const;

    static QColor colourFor(simcore::SurfaceTag tag);
    static QColor backgroundColour();
    static QColor threadColour();
    // Unit vector from the scene towards the lamp (shadows fall the other way).
    static QVector3D towardsLight();
    // Height of the background mat (mm): below the lowest vessel point.
    double backgroundZ() const;

signals:
    void captured(const QImage& image);
    void frameDisplayed(bool newSnapshot);
    void stereoFallback(const QString& message);
    void helpToggled();
    void viewChanged();

protected:
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void updateCameras();
    void onFrame();
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace ui
