#pragma once
// Mouse and keyboard as the surgeon's hands when no tracker drives the
// instruments: turns key presses and drags into InstrumentCommands in the scene
// frame, using the camera's image axes so "right" on screen is right in the view.
#include "instrument_command.h"

#include <QList>
#include <QObject>
#include <QPair>
#include <QString>

#include <array>

class QKeyEvent;

namespace ui {

class InstrumentInput : public QObject {
    Q_OBJECT
public:
    static constexpr int kInstruments = 2;
    static constexpr double kStep_mm = 0.2;           // one key press
    static constexpr double kFineStep_mm = 0.05;      // with Shift
    static constexpr double kRotateStep_rad = 0.0872664626;  // 5°
    static constexpr double kJawStep_rad = 0.05;
    static constexpr double kMaxJaw_rad = 0.6;

    explicit InstrumentInput(QObject* parent = nullptr);

    int activeInstrument() const { return active_; }
    void setActiveInstrument(int i);
    double jawOpening(int i) const { return jaw_[std::size_t(i)]; }
    void setJawOpening(int i, double rad) { jaw_[std::size_t(i)] = rad; }

    // Image axes of the current view (unit, scene frame); forward points into the screen.
    void setViewAxes(const QVector3D& right, const QVector3D& up, const QVector3D& forward);

    // Returns true if the key is an instrument binding (and emits).
    bool handleKey(const QKeyEvent& event);
    // A drag of (dx, dy) pixels with mmPerPixel in the focal plane; depth moves
    // along the view axis (vertical drag) instead of the view plane.
    void drag(double dxPixels, double dyPixels, double mmPerPixel, bool depth);

    // (keys, action) for the help overlay, translated; includes the camera keys the
    // viewport handles itself.
    static QList<QPair<QString, QString>> bindings();

signals:
    void command(const ui::InstrumentCommand& command);
    void activeInstrumentChanged(int instrument);

private:
    void emitMove(const QVector3D& t, const QVector3D& r);
    int active_ = 0;
    std::array<double, kInstruments> jaw_{0.25, 0.0};
    QVector3D right_{1, 0, 0}, up_{0, 1, 0}, forward_{0, 0, -1};
};

}  // namespace ui
