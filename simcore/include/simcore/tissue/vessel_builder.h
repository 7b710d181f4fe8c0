#pragma once
#include <simcore/tissue/mass_spring.h>
#include <simcore/tissue/vessel_def.h>

namespace simcore {

// Node layout of a built vessel: node(hull, ring, k) = (hull * rings + ring) * nodesPerRing + k,
// hull 0 = outer, 1 = inner (lumen side).
struct VesselLayout {
    int rings = 0;
    int nodesPerRing = 0;
    int node(int hull, int ring, int k) const { return (hull * rings + ring) * nodesPerRing + k; }
};

struct BuiltVessel {
    MassSpringTemplate mesh;
    VesselLayout layout;
};

// Builds the paper's double-hulled cylinder: each hull a stack of evenly spaced
// rings of evenly spaced nodes, links within rings, to neighbouring rings (axial and
// shear diagonals) and between hulls (radial and diagonal, for torsional stability),
// clamped end rings, and surface triangles (outer wall, lumen, cut end).
// Throws DefinitionError for an impossible definition.
BuiltVessel buildVessel(const VesselDef& def);

}  // namespace simcore
