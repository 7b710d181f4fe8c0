#pragma once
// The paper's suture: an articulated chain of fixed-length edges joined by
// spherical joints, the first edges held rigid as a curved needle, moved by
// follow-the-leader propagation from its constrained points.
//
// Arc position s (mm) is measured along a piece from its first node (the needle
// tip on the piece that carries the needle). Constraints sit at a continuous s,
// so the thread slides through soft constraints smoothly, not a node at a time.
//
// One step:
//   1. constraint points are read (hard: from the tool; pierce: barycentric point
//      of a tissue triangle; drape: from the object);
//   2. along the thread (1D), soft constraints slide to relieve stretch; between
//      two hard constraints the demanded path length over the thread length gives
//      the tension EA (D/l - 1), and above the breaking tension the piece breaks;
//   3. follow-the-leader from every constrained edge up and down the chain, the
//      two propagations averaged between constraints, then an exact
//      length-restoring projection (tridiagonal Newton, edges to ~1e-12);
//   4. free stretches fall under gravity (position-based, with the same exact
//      projection) and are pushed out of obstacles, tissue surfaces and the
//      thread itself (edge-edge at the thread diameter);
//   5. per-node tissue forces (uN) are produced for the tissue solve to apply.
// Events and forces are valid until the next step.
#include <simcore/math/vec.h>
#include <simcore/suture/suture_def.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace simcore {

// A point on a tissue surface: a triangle of a registered surface and barycentric
// weights, so the point follows the triangle as the tissue deforms.
struct SurfaceAnchor {
    int surface = -1;                        // index given to Suture::setSurface
    std::array<std::int32_t, 3> nodes{};     // node indices into the surface's positions
    Vec3 barycentric{1.0 / 3, 1.0 / 3, 1.0 / 3};  // weights of nodes[0..2], sum 1
};

// Plain data of a tissue surface, read at every step (pointers must stay valid).
struct SurfaceRef {
    const std::vector<Vec3>* positions = nullptr;                        // mm, MassSpringState::positions
    const std::vector<std::array<std::int32_t, 3>>* triangles = nullptr; // MassSpringTemplate::triangles, CCW from outside
    bool collide = true;                                                 // the thread rests on / is pushed out of it
};

// Rigid obstacles the thread settles on (forceps jaws as capsules, the table as a plane).
struct CapsuleObstacle {
    Vec3 a, b;            // axis end points, mm
    double radius = 0.1;  // mm
};
struct PlaneObstacle {
    Vec3 point;                       // mm
    Vec3 normal{0.0, 0.0, 1.0};       // unit, pointing to the free side
};

// Pose of the needle: maps the needle's local frame (arc in the local xy-plane,
// centre at the origin, tip at (R, 0, 0), swage at angle 2 pi arcFraction) to the scene.
struct NeedlePose {
    Vec3 position = Vec3::Zero();         // mm, image of the local origin (arc centre)
    Quat orientation = Quat::Identity();
};

enum class ConstraintKind : std::uint8_t { Hard, Pierce, Drape };

struct ConstraintState {
    ConstraintKind kind = ConstraintKind::Hard;
    bool active = false;
    bool onNeedle = false;        // hard: the needle holder holds the whole needle
    int piece = 0;
    double s = 0;                 // mm along the piece
    Vec3 point = Vec3::Zero();    // mm, where the constraint holds the thread
    Vec3 direction = Vec3::Zero();// hard only: jaw axis the thread is clamped along (zero: free)
    SurfaceAnchor anchor;         // pierce only
    Vec3 normal = Vec3::UnitZ();  // drape only: outward normal of the object at the point
    NeedlePose needlePose;        // onNeedle only
    double tensionBefore_uN = 0;  // thread tension toward smaller s
    double tensionAfter_uN = 0;   // thread tension toward larger s
    Vec3 force_uN = Vec3::Zero(); // force the thread exerts on the holder / tissue / object
};

struct SutureEvent {
    enum class Kind : std::uint8_t { Break, SlidOut, DrapeReleased };
    Kind kind = Kind::Break;
    double time_s = 0;            // simulated time of the step
    double tension_uN = 0;        // Break: the tension that broke the thread
    Vec3 position = Vec3::Zero(); // mm, where it broke / slid out / let go
    int piece = 0;                // Break: the piece that broke; the new piece is pieceCount()-1
    int newPiece = -1;            // Break: index of the second piece
    int constraint = -1;          // SlidOut, DrapeReleased
};

// Force the thread exerts on one tissue node, for the tissue solve to add.
struct TissueForce {
    int surface = -1;
    std::int32_t node = -1;
    Vec3 force_uN = Vec3::Zero();  // uN = g mm / s^2
};

class Suture {
public:
    // Laid out straight: needle swage at `swage`, thread along `direction`, the
    // needle's plane containing `direction` and `needleSide` (tip toward it).
    explicit Suture(const SutureDef& def = defaultSutureDef(), const Vec3& swage = Vec3::Zero(),
                    const Vec3& direction = Vec3::UnitX(), const Vec3& needleSide = Vec3::UnitY());
    ~Suture();
    Suture(Suture&&) noexcept;
    Suture& operator=(Suture&&) noexcept;
    // A full copy (state, constraints, caches): what a stage rolls back to.
    Suture(const Suture& other);
    Suture& operator=(const Suture& other);

    const SutureDef& def() const;

    // Pieces: 1 until the thread breaks; piece 0 keeps the needle.
    int pieceCount() const;
    const std::vector<Vec3>& positions(int piece) const;     // mm, nodes along the piece
    const std::vector<double>& restLengths(int piece) const; // mm, edge i joins nodes i, i+1
    double pieceLength(int piece) const;                     // mm
    bool hasNeedle(int piece) const;
    int needleEdgeCount(int piece) const;                    // rigid edges at the piece's start (0 without needle)
    double swageArc(int piece) const;                        // mm, s of the needle's swage (0 without needle)
    // Pose of the rigid needle on `piece` (the needle holder's pose while it is
    // held, else the fit the chain keeps it rigid with). DefinitionError for a
    // piece without the needle.
    NeedlePose needlePose(int piece) const;
    Vec3 pointAt(int piece, double s) const;                 // mm
    // Replace a piece's shape (edge lengths must match to 1e-9 relative, else
    // DefinitionError); velocities reset. For scripted set-ups and tests.
    void setPositions(int piece, const std::vector<Vec3>& x);

    // Constraints; ids stay valid (released ones become inactive).
    int grasp(int piece, double s, const Vec3& point, const Vec3& jawAxis = Vec3::Zero());
    int graspNeedle(const NeedlePose& pose);
    int pierce(int piece, double s, const SurfaceAnchor& anchor);
    int drape(int piece, double s, const Vec3& point, const Vec3& outwardNormal);
    void moveHard(int id, const Vec3& point, const Vec3& jawAxis = Vec3::Zero());
    void moveNeedle(int id, const NeedlePose& pose);
    void moveDrape(int id, const Vec3& point, const Vec3& outwardNormal);
    void release(int id);
    const ConstraintState& constraint(int id) const;
    int constraintCount() const;

    // Environment.
    void setSurface(int surface, const SurfaceRef& ref);
    void addCapsule(const CapsuleObstacle& c);
    void addPlane(const PlaneObstacle& p);
    void clearObstacles();
    void setGravityEnabled(bool on);  // off: purely kinematic follow-the-leader
    void setSelfContactEnabled(bool on);

    void step(double dt_s);
    double time() const;  // s

    const std::vector<SutureEvent>& events() const;         // this step's
    const std::vector<TissueForce>& tissueForces() const;   // this step's

    // Largest |edge length / rest length - 1| over all pieces (0 unless stretched
    // between two hard constraints).
    double maxEdgeStrain() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

// A piece's nodes after node `from` laid along a polyline that starts at
// x[from], each at its rest length from the one before (the first point that
// far on along the path), so the chain keeps exact edge lengths; past the
// path's end the thread goes on straight. For setPositions: a stitch already
// made, a thread laid over or under things. DefinitionError "path_mm[i]" for a
// non-finite point or one repeating the point before it.
std::vector<Vec3> threadAlongPath(std::vector<Vec3> x, const std::vector<double>& rest, int from, const std::vector<Vec3>& path);

}  // namespace simcore
