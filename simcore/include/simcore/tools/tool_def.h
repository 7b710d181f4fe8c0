#pragma once
// Tool geometry as data. Every microsurgical tool here is a pair of rigid jaws
// (or blades) on a hinge, at the end of a shaft; the pose a tracker gives is
// the tool tip.
//
// Tool frame (right-handed, mm): origin at the jaw tips' meeting point when the
// jaws are closed (the tracked tip), +x from the hinge towards the tips, jaws
// opening in the x-z plane (upper jaw towards +z), y across the jaw width. The
// hinge is at (-jawLength_mm, 0, 0); the shaft runs from the hinge along -x.
// A jaw opening o in [0, 1] rotates each jaw about the hinge's y axis by
// ±o * maxOpening_deg / 2.
#include <cstdint>
#include <string>

namespace simcore {

enum class ToolKind : std::uint8_t { Forceps, NeedleHolder, MicroScissors };

struct ToolDef {
    ToolKind kind = ToolKind::Forceps;
    std::string name = "forceps";
    double jawLength_mm = 3.0;        // hinge to tip along each jaw, mm
    double jawWidth_mm = 0.5;         // across the jaw (y), mm
    double jawThickness_mm = 0.25;    // behind each jaw's inner face, mm
    double maxOpening_deg = 30.0;     // angle between the inner faces at opening 1, degrees
    double graspClosure = 0.25;       // closing below this opening grasps; opening above releases (0..1)
    double graspMargin_mm = 0.02;     // points this far outside the inner faces still count as between, mm
    double shaftLength_mm = 20.0;     // drawn shaft behind the hinge, mm
    double shaftWidth_mm = 0.8;       // drawn shaft's square cross-section, mm
};

// Shipped defaults (documented in docs/runtime.md): Dumont #5-style jeweller's
// forceps, a Castroviejo-style micro needle holder with short broad jaws, and
// straight micro-scissors with 4 mm blades.
ToolDef defaultForcepsDef();
ToolDef defaultNeedleHolderDef();
ToolDef defaultMicroScissorsDef();
ToolDef defaultToolDef(ToolKind kind);

// Throws DefinitionError naming the field.
void validate(const ToolDef& def);

}  // namespace simcore
