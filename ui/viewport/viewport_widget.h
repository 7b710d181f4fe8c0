#pragma once
// The 3D view of the simulation. A plain QWidget facade: no Qt3D type crosses
// this header, so the rest of the ui never depends on Qt3D (deprecated upstream
// from Qt 6.8) and the renderer can be replaced behind it.
#include <simcore/math/vec.h>
#include <simcore/runtime/render_snapshot.h>

#include <QImage>
#include <QPointF>
#include <QWidget>

#include <memory>

namespace ui {

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(QWidget* parent = nullptr);
    ~ViewportWidget() override;

    // Draws this snapshot from the next frame on. Positions are uploaded for every
    // object; index buffers only when an object's topology revision changes.
    void showSnapshot(const simcore::RenderSnapshot& snapshot);

    // Top-down microscope view framing everything shown so far.
    void resetView();

    // Where a scene point (mm) lands in the rendered image, in pixels of the
    // capture (origin top left). For tests and overlays.
    QPointF projectToPixel(const simcore::Vec3& p) const;

    // Asks the renderer for the next frame; `captured` fires with it.
    void requestCapture();

    static QColor colourFor(simcore::SurfaceTag tag);
    static QColor backgroundColour();

signals:
    void captured(const QImage& image);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace ui
