#pragma once
// Knot recognition from the thread's geometry.
//
// The thread is closed far outside its own bounding sphere (each end continued
// outward from the centroid, the two far points joined around the outside), then
// projected along the view direction into a knot diagram (crossings with
// over/under). The diagram gives |Alexander polynomial at -1| (the knot
// determinant), a topological invariant, so every view direction gives the same
// value. A surgical throw closes to a (2, m) torus knot: a single throw to the
// trefoil (determinant 3), a double (surgeon's) throw to the cinquefoil (5); a
// stack of throws is their connected sum, so det = 3^singles * 5^doubles.
// The throws themselves are the places where the two strands touch (contact
// clusters in 3D); each throw's handedness is the sign of its writhe (Gauss
// double integral over the cluster's segment pairs), its order the order of the
// clusters along the thread from the loop outward.
//
// Labels (JSON metrics): "none", "single" (one single throw), "surgeons" (one
// double throw), "square" (two or more throws, each of opposite handedness to
// the one before; the first may be double), "granny" (two consecutive throws of
// the same handedness).
#include <simcore/math/vec.h>

#include <string>
#include <vector>

namespace simcore {

struct KnotParams {
    double contactDistance_mm = 0.1;   // strands closer than this touch (5 diameters of 10-0); halved, twice at most, where tight throws touch all along
    double minArcSeparation_mm = 0.4;  // closer than this along the thread is the same strand
    int clusterGap = 4;                // segments: contact pairs this close in both strands form one throw
};

struct KnotThrow {
    bool isDouble = false;  // surgeon's (two wraps)
    int handedness = 0;     // +1 / -1: sign of the throw's writhe
    double writhe = 0;      // mean signed crossing number of the throw's contact pairs
    double sInner = 0;      // mm, arc position of the throw on the first strand
};

struct KnotResult {
    std::string label = "none";
    int throws = 0;
    std::vector<KnotThrow> throwList;  // in tying order (first throw nearest the loop)
    long long determinant = 1;         // |Delta(-1)| of the closed thread (view-independent)
    int crossings = 0;                 // in this view's diagram
    double loopLength_mm = 0;          // tightness: thread length of the loop the first throw closes
    bool recognised = true;            // false: knotted, but not a stack of surgical throws
};

// thread: node positions along the thread (mm); viewDirection: any non-zero vector.
KnotResult recogniseKnot(const std::vector<Vec3>& thread, const Vec3& viewDirection, const KnotParams& params = {});

// The knot determinant of the closed thread seen along viewDirection (the
// diagram part of recogniseKnot, exposed for tests and tools).
long long knotDeterminant(const std::vector<Vec3>& thread, const Vec3& viewDirection, int* crossings = nullptr);

// Slip: a knot slipped when its loop grew by more than slipTolerance_mm after it
// was tightest, or it came undone after having been tied.
class KnotMonitor {
public:
    explicit KnotMonitor(double slipTolerance_mm = 0.2) : tolerance_(slipTolerance_mm) {}
    // Returns true when this result shows a slip.
    bool update(const KnotResult& r);
    bool slipped() const { return slipped_; }
    double tightestLoop_mm() const { return tightest_; }

private:
    double tolerance_;
    double tightest_ = 1e300;
    bool tied_ = false;
    bool slipped_ = false;
};

}  // namespace simcore
