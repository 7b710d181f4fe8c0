#pragma once
// Measurements shared by the suture tests.
#include <simcore/suture/suture.h>

#include <algorithm>
#include <cmath>

namespace simcore::test {

// Largest |edge length / rest length - 1| over every piece of the thread: the
// inextensibility the chain must keep after every step.
inline double maxRelativeEdgeError(const Suture& s)
{
    double m = 0;
    for (int p = 0; p < s.pieceCount(); ++p) {
        const auto& x = s.positions(p);
        const auto& r = s.restLengths(p);
        for (std::size_t i = 0; i < r.size(); ++i) m = std::max(m, std::abs((x[i + 1] - x[i]).norm() / r[i] - 1.0));
    }
    return m;
}

}  // namespace simcore::test
