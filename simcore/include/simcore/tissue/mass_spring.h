#pragma once
// Mass-spring mesh: an immutable template (rest shape, links, stiffness laws,
// surface) shared by every instance, and per-instance state (x, v).
// Structure of arrays: each per-node or per-link property is one contiguous array.
#include <simcore/math/vec.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace simcore {

// Force-stretch law of one link set. The link force magnitude is
// k(ε)·(l − l0) with ε = (l − l0)/l0 the engineering strain and
//   constant:      k(ε) = k0
//   exponential:   k(ε) = k0 · exp(b·max(ε, 0))   (strain stiffening of arterial wall)
struct StiffnessLaw {
    enum class Kind : std::uint8_t { Constant, Exponential };
    Kind kind = Kind::Constant;
    double k0 = 0.0;                // stiffness at zero strain, g/s^2 (= uN/mm; 1 N/mm = 1e6)
    double stiffening = 0.0;        // b, dimensionless (exponential only)
    double damageStrain = 0.3;      // over-strain event above this strain
    double failureStrain = 0.6;     // the link tears above this strain
    std::string name;               // "circumferential", "axial", "shear", "radial", ...
};

// Optional structured layout of the nodes, for solvers that exploit it (the geometric
// multigrid preconditioner): node(layer, ring, k) = (layer * rings + ring) * around + k,
// k periodic around the ring. buildVessel() fills it; empty (all 0) for any other mesh.
struct NodeGrid {
    int layers = 0;  // wall layers (hulls), not coarsened
    int rings = 0;   // along the axis
    int around = 0;  // per ring, periodic
    bool empty() const { return layers <= 0 || rings <= 0 || around <= 0; }
    std::size_t nodeCount() const { return static_cast<std::size_t>(layers) * rings * around; }
    int node(int layer, int ring, int k) const { return (layer * rings + ring) * around + k; }
};

// Surface a triangle belongs to, for drawing and collision.
enum class SurfaceTag : std::uint8_t { Outer, Lumen, CutEnd, ClampedEnd };

struct MassSpringTemplate {
    // Per node
    std::vector<Vec3> restPositions;    // mm
    std::vector<double> masses;         // g
    std::vector<double> damping;        // g/s
    std::vector<std::uint8_t> fixed;    // 1: position comes from memory (clamp), not the solver

    // Per link
    std::vector<std::array<std::int32_t, 2>> links;  // node indices i, j
    std::vector<double> restLengths;                 // mm
    std::vector<std::uint16_t> linkLaw;              // index into laws
    std::vector<double> linkScale;                   // multiplies the law's k0 (non-homogeneous tissue)
    std::vector<StiffnessLaw> laws;

    // Surface (counter-clockwise seen from outside the material)
    std::vector<std::array<std::int32_t, 3>> triangles;
    std::vector<SurfaceTag> triangleTags;

    NodeGrid grid;  // optional; must cover exactly nodeCount() nodes when set

    std::size_t nodeCount() const { return restPositions.size(); }
    std::size_t linkCount() const { return links.size(); }
};

struct MassSpringState {
    std::vector<Vec3> positions;   // mm
    std::vector<Vec3> velocities;  // mm/s
    // Per node: 1 while a tool holds the node; its position is then set by the caller
    // before each step and the solvers leave it alone (like MassSpringTemplate::fixed).
    std::vector<std::uint8_t> held;
    // Per link: 1 once the link has torn (it no longer exerts force). Instance state,
    // so the template stays shared and immutable.
    std::vector<std::uint8_t> broken;
    // Per link: 1 while the link is above its law's damageStrain; the over-strain
    // event is reported when this flips from 0 to 1.
    std::vector<std::uint8_t> overStrained;
    // Per node: external force (suture, contact, tool pressure), uN. Empty means none
    // (restState() leaves it empty); otherwise exactly one entry per node. Constant over
    // a step: every solver adds it to the node forces, and the potential energy gets
    // -sum f_ext . x so line searches and energy guards stay consistent. Ignored on
    // fixed and held nodes (their positions are prescribed; the entry only shows up in
    // their reaction).
    std::vector<Vec3> externalForces;

    bool constrained(const MassSpringTemplate& mesh, std::size_t node) const
    {
        return mesh.fixed[node] != 0 || held[node] != 0;
    }
};

// Instance state at rest, zero velocity, nothing held or broken, no external force
// (externalForces empty).
MassSpringState restState(const MassSpringTemplate& mesh);

// Refuses degenerate meshes with a DefinitionError naming the first bad element:
// links to missing nodes, zero-length links, zero or negative masses, bad law indices.
void validate(const MassSpringTemplate& mesh);

}  // namespace simcore
