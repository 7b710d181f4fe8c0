#pragma once
// The tissue tracking benchmark's scene: a vessel clamped at both ends, a grab of
// five outer nodes at mid-length ramped over 30 frames to delta (lifting along +z),
// a second grab of five nodes at a quarter of the length added at frame 15 and
// ramped to delta by frame 30 (sideways, along its outward normal).
#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/vessel_builder.h>

#include <QString>

#include <vector>

namespace microsim::bench::tissue {

struct Scenario {
    simcore::VesselDef def;
    simcore::BuiltVessel vessel;
    double deltaFraction = 0.2;  // delta / outer radius
    double delta_mm = 0.1;
    int frames = 30;
    int secondGrabFrame = 15;
    std::vector<int> grab1, grab2;
    simcore::Vec3 dir1, dir2;  // unit pull directions

    Scenario(int approxNodes, double deltaFraction);
    int nodes() const { return static_cast<int>(vessel.mesh.nodeCount()); }
    // Holds and places the grabbed nodes of frame f (1..frames).
    void apply(simcore::MassSpringState& s, int frame) const;
    // Max node distance to the reference, as a fraction of delta.
    double error(const simcore::MassSpringState& s, const std::vector<simcore::Vec3>& ref) const;
};

using Frames = std::vector<std::vector<simcore::Vec3>>;

struct References {
    Frames frames;  // [frame - 1][node]
    double worstResidual = 0.0;                      // relative, over the frames
    int escapes = 0;                                 // saddle points the path left
    bool fromCache = false;
    double seconds = 0.0;                            // computing time (0 when cached)
};

// Converged stable equilibrium of every frame, following the path from the rest
// shape: Newton with a direct sparse factorisation to a relative residual of 1e-10,
// descending only and leaving any saddle point it comes to
// (NewtonSolver::solveStable), so that every frame is a local energy minimum.
// Cached in cacheDir (empty: no cache) under a key of the scene's parameters.
References computeReferences(const Scenario& sc, const QString& cacheDir);

}  // namespace microsim::bench::tissue
