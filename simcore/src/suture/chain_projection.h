#pragma once
// Exact edge-length projection of a chain (Goldenthal et al. 2007 "fast
// projection", specialised to a chain: the constraint Jacobian times the inverse
// mass times its transpose is tridiagonal, so each Newton step is one O(n) solve).
#include <simcore/math/vec.h>

#include <cstdint>
#include <vector>

namespace simcore::detail {

struct ChainProjectionWork {
    std::vector<Vec3> d, dx;
    std::vector<double> diag, off, rhs, lambda, cp, invRest;
};

// Nodes first..last (inclusive) of x, edge i joins i and i+1 with rest[i].
// invMass[i] == 0 pins node i. Returns the final max relative length error.
double projectChainLengths(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass,
                           int first, int last, ChainProjectionWork& w, int maxIterations = 30, double tolerance = 1e-11);

}  // namespace simcore::detail
