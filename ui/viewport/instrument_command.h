#pragma once
// What mouse and keyboard ask of an instrument when no tracker drives it. The
// runtime turns these into samples of its MouseKeyboardSource; the static viewing
// mode applies them to its own copy of the instruments. Scene frame, mm and rad.
#include <QMetaType>
#include <QVector3D>

namespace ui {

struct InstrumentCommand {
    int instrument = 0;            // index into RenderSnapshot::instruments (0 forceps, 1 needle holder)
    QVector3D translation_mm;      // move of the tip, scene frame
    QVector3D rotation_rad;        // axis × angle about the tip, scene frame
    double jawOpening_rad = 0.0;   // absolute jaw opening asked for
};

}  // namespace ui

Q_DECLARE_METATYPE(ui::InstrumentCommand)
