#pragma once
// How the two eyes of the microscope reach the screen. Plain values, no Qt3D.
#include <QString>

#include <optional>

namespace ui {

enum class StereoMode {
    Mono,         // one centred eye
    SideBySide,   // left eye in the left half, right eye in the right half (parallel viewing)
    CrossEyed,    // halves swapped: right eye on the left (cross-eyed free viewing)
    Anaglyph,     // left eye written to red only, right eye to green and blue (red/cyan glasses)
    QuadBuffer,   // left and right back buffers of a stereo OpenGL context
};

enum class Eye { Centre, Left, Right };

// Command-line names: mono, side-by-side, cross-eyed, anaglyph, quad-buffer.
QString stereoModeName(StereoMode mode);
std::optional<StereoMode> stereoModeFromName(const QString& name);

}  // namespace ui
