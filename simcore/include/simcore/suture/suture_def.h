#pragma once
// Definition of a needle-and-thread suture, every field with its unit.
// Defaults: 10-0 monofilament nylon on a 3/8-circle needle (microvascular anastomosis).
#include <simcore/math/vec.h>

namespace simcore {

struct SutureDef {
    double length_mm = 25.0;           // thread length behind the needle's swage (>= 20)
    // Edge length of the articulated thread, mm. At most 0.1 mm where the thread is
    // in contact or knotted: the default, used along the whole thread (no adaptive
    // refinement). Up to 0.5 mm is accepted for kinematic-only uses.
    double segmentLength_mm = 0.1;
    // USP 10-0 diameter range is 0.020-0.029 mm; the scene uses the lower limit.
    double diameter_mm = 0.02;
    // EA = E * pi d^2 / 4 with E = 3 GPa (polyamide 6/6 monofilament, 2-4 GPa):
    // 3000 N/mm^2 * 3.1416e-4 mm^2 = 0.942 N = 9.42e5 uN (g mm/s^2).
    double axialStiffness_uN = 9.42e5;
    // USP monograph "Nonabsorbable Surgical Suture", Class I (monofilament nylon),
    // size 10-0 (metric 0.2): knot-pull tensile strength, average minimum 0.024 kgf
    // = 0.235 N. Straight pull of commercial 10-0 nylon is higher (0.3-0.5 N); the
    // knot-pull figure is the documented floor a trainee must not exceed.
    double breakingTension_uN = 2.35e5;
    double density_g_per_mm3 = 1.14e-3; // polyamide 6/6, 1140 kg/m^3
    // Needle: a circular arc of arcFraction of a full circle (3/8 = 135 degrees)
    // whose end points are needleChord_mm apart; radius = chord / (2 sin(pi * arcFraction)).
    double needleChord_mm = 3.5;
    double needleArcFraction = 0.375;  // of a full circle, dimensionless (0, 0.75]
    int needleEdges = 8;               // rigid edges of the needle polygon (>= 1)
    double needleMass_g = 2.0e-4;      // 0.2 mg stainless steel needle
    // Dynamics of the free stretches (position-based, exact edge lengths).
    Vec3 gravity_mm_per_s2{0.0, 0.0, -9810.0};
    double velocityDamping = 0.1;      // fraction of the velocity removed per step, dimensionless [0, 1]
    // The medium. 0: air, the inertial model above (terminal speed about
    // 90 mm/s at 1 ms steps; slender-body drag in air gives about 70 mm/s).
    // > 0: a liquid (a field irrigated with saline), where the thread is
    // overdamped (its relaxation time, about 0.2 ms, is shorter than a step):
    // no momentum is carried between steps and free nodes sink at this speed
    // along gravity. 10-0 nylon across saline: 0.24 mm/s (Lamb's drag
    // 4 pi mu U / ln(7.4 / Re), mu = 1e-3 Pa s, against the buoyant weight
    // (1140 - 1005) kg/m^3 * g * pi d^2 / 4), mm/s, >= 0.
    double sinkSpeed_mm_per_s = 0.0;
    int contactIterations = 4;         // most contact / length alternations per step (>= 1); they stop once a pass moves nothing
    // Soft constraints let go when the thread leaves them: pierce when the thread
    // end passes the hole, drape when the thread pulls away from the object.
    double drapeReleaseCosine = 0.2;   // release a drape when the thread's pull points this far out of its surface, dimensionless
};

// 10-0 nylon with a 3.5 mm chord 3/8-circle needle.
SutureDef defaultSutureDef();

// Throws DefinitionError naming the first bad field.
void validate(const SutureDef& def);

// Derived needle geometry.
double needleRadius(const SutureDef& def);     // mm
double needleArcLength(const SutureDef& def);  // mm, along the needle from tip to swage

}  // namespace simcore
