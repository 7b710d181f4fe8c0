#pragma once
// One collision engine of the benchmark: the same per-step work (refit, then each
// query), each returning its contact count so that engines can be compared.
#include "bench_collision_scene.h"

#include <memory>
#include <string>

namespace microsim::bench::collision {

enum Phase : int {
    Refit,
    Grasp,         // ball at each forceps tip vs both vessels' faces
    Pierce,        // each needle edge vs both vessels' faces (crossings)
    Swept,         // each needle edge swept over the step vs both vessels' moving faces
    ThreadSelf,    // thread capsules vs themselves, adjacent segments excluded
    ThreadVessel,  // thread capsules vs both vessels' faces (draping)
    ThreadJaw,     // thread capsules vs both forceps' faces
    Prodding,      // forceps faces vs vessel faces (triangle-triangle), 2 x 2 pairs
    Closest,       // needle tip's distance to each vessel
    PhaseCount
};
const char* phaseName(int phase);

class Engine {
public:
    virtual ~Engine() = default;
    virtual const char* name() const = 0;
    virtual bool supports(int phase) const { (void)phase; return true; }
    // Runs one phase on the scene's current shapes and returns its contact count
    // (Closest: the number of distances found; `closest` receives their sum, mm).
    virtual long run(int phase, const Scene& scene, double& closest) = 0;
    // The range of counts an engine with a distance tolerance of kBand mm could
    // report on this phase's shapes (untimed, after run): [contacts deeper than
    // kBand, contacts with the reach grown by kBand]. False when the phase has none.
    virtual bool band(int phase, const Scene& scene, long& lo, long& hi)
    {
        (void)phase, (void)scene, (void)lo, (void)hi;
        return false;
    }
};

// FCL decides capsule and sphere contacts with GJK/MPR to a tolerance of 1e-6
// (libccd's default), so contacts within that of the reach may go either way.
constexpr double kBand = 1e-6;  // mm

std::unique_ptr<Engine> makeMicrosimEngine(const Scene& scene);
// SphereTreeDef::refitMargin_mm of the microsim engine's vessel trees (mm, default 0: exact partial refits).
void setMicrosimVesselMargin(double mm);
std::unique_ptr<Engine> makeBruteForceEngine(const Scene& scene);
std::unique_ptr<Engine> makeFclAabbEngine(const Scene& scene);
std::unique_ptr<Engine> makeFclObbrssEngine(const Scene& scene);

}  // namespace microsim::bench::collision
