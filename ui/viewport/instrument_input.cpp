#include "instrument_input.h"

#include <QCoreApplication>
#include <QKeyEvent>

#include <algorithm>

namespace ui {

InstrumentInput::InstrumentInput(QObject* parent) : QObject(parent) {}

void InstrumentInput::setActiveInstrument(int i)
{
    i = std::clamp(i, 0, kInstruments - 1);
    if (i == active_) return;
    active_ = i;
    emit activeInstrumentChanged(i);
}

void InstrumentInput::setViewAxes(const QVector3D& right, const QVector3D& up, const QVector3D& forward)
{
    right_ = right;
    up_ = up;
    forward_ = forward;
}

void InstrumentInput::emitMove(const QVector3D& t, const QVector3D& r)
{
    InstrumentCommand c;
    c.instrument = active_;
    c.translation_mm = t;
    c.rotation_rad = r;
    c.jawOpening_rad = jaw_[std::size_t(active_)];
    emit command(c);
}

bool InstrumentInput::handleKey(const QKeyEvent& event)
{
    const float step = float(event.modifiers() & Qt::ShiftModifier ? kFineStep_mm : kStep_mm);
    const float rot = float(kRotateStep_rad);
    switch (event.key()) {
    case Qt::Key_1: setActiveInstrument(0); return true;
    case Qt::Key_2: setActiveInstrument(1); return true;
    case Qt::Key_Tab: setActiveInstrument((active_ + 1) % kInstruments); return true;
    case Qt::Key_Left: emitMove(-right_ * step, {}); return true;
    case Qt::Key_Right: emitMove(right_ * step, {}); return true;
    case Qt::Key_Up: emitMove(up_ * step, {}); return true;
    case Qt::Key_Down: emitMove(-up_ * step, {}); return true;
    case Qt::Key_PageUp: emitMove(-forward_ * step, {}); return true;   // towards the microscope
    case Qt::Key_PageDown: emitMove(forward_ * step, {}); return true;  // into the field
    case Qt::Key_Q: emitMove({}, forward_ * rot); return true;
    case Qt::Key_E: emitMove({}, -forward_ * rot); return true;
    case Qt::Key_W: emitMove({}, right_ * rot); return true;
    case Qt::Key_S: emitMove({}, -right_ * rot); return true;
    case Qt::Key_A: emitMove({}, up_ * rot); return true;
    case Qt::Key_D: emitMove({}, -up_ * rot); return true;
    case Qt::Key_O:
        jaw_[std::size_t(active_)] = std::min(kMaxJaw_rad, jaw_[std::size_t(active_)] + kJawStep_rad);
        emitMove({}, {});
        return true;
    case Qt::Key_C:
        jaw_[std::size_t(active_)] = std::max(0.0, jaw_[std::size_t(active_)] - kJawStep_rad);
        emitMove({}, {});
        return true;
    default: return false;
    }
}

void InstrumentInput::drag(double dxPixels, double dyPixels, double mmPerPixel, bool depth)
{
    const float s = float(mmPerPixel);
    if (depth)
        emitMove(forward_ * float(dyPixels) * s, {});
    else
        emitMove(right_ * float(dxPixels) * s - up_ * float(dyPixels) * s, {});
}

QList<QPair<QString, QString>> InstrumentInput::bindings()
{
    static const char* const kBindings[][2] = {
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "1 / 2 / Tab"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Select forceps / needle holder / the other instrument")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Arrow keys"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Move the instrument in the view plane (Shift: fine)")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Page Up / Page Down"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Move the instrument towards / away from the microscope")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Left drag"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Move the instrument in the view plane")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Ctrl + left drag"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Move the instrument in depth")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Q / E, W / S, A / D"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Rotate the instrument about the view axis, the image x axis, the image y axis")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "O / C"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Open / close the jaws")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Right drag"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Orbit the microscope about the focus")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Middle drag"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Move the focus point")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "Mouse wheel, + / -"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Magnification ×5 to ×25")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "R"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Reset the view")},
        {QT_TRANSLATE_NOOP("ui::InstrumentInput", "F1 / H"), QT_TRANSLATE_NOOP("ui::InstrumentInput", "Show or hide this help")},
    };
    QList<QPair<QString, QString>> list;
    for (const auto& b : kBindings)
        list.append({QCoreApplication::translate("ui::InstrumentInput", b[0]),
                     QCoreApplication::translate("ui::InstrumentInput", b[1])});
    return list;
}

}  // namespace ui
