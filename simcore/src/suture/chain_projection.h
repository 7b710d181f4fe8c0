#pragma once
// Exact edge-length projection of a chain (Goldenthal et al. 2007 "fast
// projection", specialised to a chain: the constraint Jacobian times the inverse
// mass times its transpose is tridiagonal, so each Newton step is one O(n) solve).
#include <simcore/math/vec.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace simcore::detail {

struct ChainProjectionWork {
    std::vector<Vec3> d, dx, hx;
    std::vector<double> diag, off, rhs, lambda, cp, invRest;
    std::vector<int> active;                      // rows of PairRows with a node that moves in this run
    std::vector<double> ycol, scratch;            // T^-1 B column-major (edges x rows); one column of B
    std::vector<std::pair<int, double>> bnz;      // B's nonzeros, eight slots a row
    std::vector<int> bnzCount;
};

// Directions along which a node may not move in the projection: the normals of the
// obstacles a contact pass has put it against. The projection then slides it over
// them (the node's mobility is its inverse mass times the projector onto the
// directions' orthogonal complement), so it cannot press it back in, and J W J^T
// stays tridiagonal.
struct NormalLocks {
    std::vector<std::uint8_t> count;       // per node, 0..3
    std::vector<std::array<Vec3, 3>> dir;  // orthonormal, count[i] of them
    void reset(std::size_t nodes)
    {
        count.assign(nodes, 0);
        dir.resize(nodes);
    }
    // Locks the direction of n (any length): it replaces a lock within 30 degrees of
    // it (the same obstacle, a little further round), else adds one, up to three.
    void add(int i, const Vec3& n);
    bool any() const;
    Vec3 free(int i, Vec3 v) const
    {
        for (int k = 0; k < count[i]; ++k) v -= dir[i][k].dot(v) * dir[i][k];
        return v;
    }
};

// Linear rows the projection keeps exactly: sum_k w[k] * n . x[node[k]] = target.
// A self-contact pair is one row (its two edges' closest points, barycentric weights
// +a0, +a1, -b0, -b1, the pair's normal, the diameter): the projection slides the
// strands along each other but cannot pull them back into each other, and a
// projection that starts inside (after the fallback sweeps) puts them back out.
struct PairRows {
    struct Row {
        std::array<int, 4> node{};
        std::array<double, 4> w{};
        Vec3 n = Vec3::UnitZ();
        double target = 0.0;
    };
    std::vector<Row> rows;
};

// The symmetric positive definite tridiagonal system of m rows (diagonal diag, off[e]
// joining rows e and e + 1) solved for lambda, by elimination from both ends toward a
// middle row (a twisted factorization): its two chains of divisions are independent,
// and the processor overlaps them, where a one-way Thomas sweep waits for each
// division in turn (most of a Newton iteration's time). A row whose pivot vanishes (a
// free node between two pins, both edges in one line) keeps its own diagonal instead
// of giving an infinite step. cp is m doubles of scratch.
void solveTridiagonal(const double* diag, const double* off, const double* rhs, double* cp, double* lambda, int m);

// Nodes first..last (inclusive) of x, edge i joins i and i+1 with rest[i].
// invMass[i] == 0 pins node i. Returns the final max relative length error.
double projectChainLengths(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass,
                           int first, int last, ChainProjectionWork& w, int maxIterations = 30, double tolerance = 1e-11,
                           const NormalLocks* locks = nullptr, const PairRows* pairs = nullptr);

}  // namespace simcore::detail
