#pragma once
// Definition of a double-hulled vessel segment, every field with its unit.
#include <simcore/math/vec.h>

#include <cstdint>

namespace simcore {

// A tube is a vessel end; a sheet is a flat practice membrane of the same
// double-layered construction: "rings" are rows across the sheet from its far
// edge to its slit edge, "nodes per ring" run across it (width_mm), the outer
// hull is the upper face (+ up, the first direction perpendicular to the axis
// from +z), the lumen hull the lower face, wallThickness_mm the sheet's thickness.
enum class VesselShape : std::uint8_t { Tube, Sheet };

struct VesselDef {
    VesselShape shape = VesselShape::Tube;
    double width_mm = 4.0;             // sheet only: across the sheet, mm
    bool clampSides = true;            // sheet only: the two side edges are held (a pinned practice pad)
    double outerRadius_mm = 0.5;       // 1 mm artery: outer diameter 1 mm
    double wallThickness_mm = 0.125;   // arterial wall of a 1 mm artery: 0.1-0.15 mm
    double length_mm = 6.0;            // from the clamp to the cut end
    int rings = 30;                    // rings per hull along the axis (>= 2)
    int nodesPerRing = 24;             // nodes per ring (>= 3)
    double density_g_per_mm3 = 1.06e-3;  // soft tissue ~1060 kg/m^3
    // Young's modulus of arterial wall at small strain: ~1 MPa
    // (Holzapfel, Gasser & Ogden 2000, J. Elasticity 61:1-48; adventitia/media
    // small-strain moduli 0.5-2 MPa). 1 MPa = 1 N/mm^2.
    double youngsModulus_MPa = 1.0;
    double stiffening = 5.0;           // exponential strain stiffening b (dimensionless)
    double damping_per_s = 50.0;       // node damping as a multiple of node mass, 1/s
    // Non-homogeneous wall: link stiffness scales linearly from 1 at the first ring
    // to 1 + stiffnessGradient at the last (e.g. a wall stiffer towards the clamp: < 0).
    double stiffnessGradient = 0.0;    // dimensionless
    bool clampStart = true;            // ring at the axial start is clamped
    bool clampEnd = false;             // ring at the axial end (the cut) is clamped
    Vec3 origin{-6.0, 0.0, 0.0};       // centre of the first ring, mm (scene frame)
    Vec3 axis{1.0, 0.0, 0.0};          // unit direction from the first to the last ring
};

// A sensible default: a 1 mm artery end reaching the anastomosis gap at x = 0.
VesselDef defaultVesselDef();

// The default vessel resolved to about approxNodes nodes (2 hulls x rings x
// nodesPerRing), ring spacing close to the circumferential node spacing.
// The benchmark presets are 1000, 3000, 10000 and 30000.
VesselDef vesselPreset(int approxNodes);

}  // namespace simcore
