#pragma once
// Exact edge-length projection of a chain (Goldenthal et al. 2007 "fast
// projection", specialised to a chain), with point constraints inside edges.
//
// Rows are grouped by edge: the edge's length row, then the three rows of a
// point constraint on it, if any. A row only touches its edge's two nodes, so
// J M^-1 J^T couples an edge's rows with those of its two neighbours: a
// variable-band (envelope) matrix, tridiagonal where no point sits. Each Newton
// step is one O(n) envelope LDL^T solve.
#include <simcore/math/vec.h>

#include <cstdint>
#include <vector>

namespace simcore::detail {

// (1 - f) x[edge] + f x[edge + 1] == target: the thread passes through the
// constraint point at its arc position, and the edge is free to turn about it
// (a spherical joint at the constraint, not a clamp).
struct ChainPoint {
    int edge = 0;
    double f = 0.0;               // fraction along the edge, [0, 1]
    Vec3 target = Vec3::Zero();   // mm
};

struct ChainProjectionWork {
    std::vector<Vec3> d, x0, dx, g0, g1;  // g0, g1: each row's gradient at its edge's two nodes
    std::vector<double> rhs, lambda, vals, diagD;
    std::vector<int> rowEdge, rowComp, rowFirst, rowOffset, groupStart, pointOfEdge;
    std::vector<double> savedInvMass;
    // Statistics since the last reset (read by the bench and tests).
    long long calls = 0, fallbacks = 0, iterations = 0;
};

// Nodes first..last (inclusive) of x, edge i joins i and i+1 with rest[i].
// invMass[i] == 0 pins node i. Points: at most one per edge, on edges whose
// nodes both move (the caller pins the edge otherwise), sorted by edge.
// Returns the final max relative error (lengths, and point distance over the
// edge length).
double projectChainLengths(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass,
                           int first, int last, ChainProjectionWork& w, const std::vector<ChainPoint>& points = {},
                           int maxIterations = 30, double tolerance = 1e-11);

}  // namespace simcore::detail
