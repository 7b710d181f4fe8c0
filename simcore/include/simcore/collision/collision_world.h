#pragma once
// The collision stage's scene: objects (one sphere tree each over an external
// positions array), the interaction table that says which object pairs are
// tested, and the contact arrays of the last step.
//
// Per step: setPositions() for each object that moved, then step(). step() refits
// the moved objects' trees (rebuilding degraded ones), runs the broad phase
// (bounding spheres of the whole objects) on the pairs the table names and the
// objects that asked for self-collision, then the narrow phase. Pairs the table does not
// name are never tested. The contact arrays stay valid until the next step().
#include <simcore/collision/queries.h>

#include <string>

namespace simcore {

struct CollisionObjectDef {
    std::string name;            // unique in the world; the interaction table refers to it
    PrimitiveList primitives;    // over the positions passed to addObject / setPositions
    bool selfCollision = false;  // test against itself (primitives sharing a node never touch)
    SphereTreeDef tree;
};

struct InteractionDef {
    std::string a, b;         // object names, a != b
    // false: discrete contact of the end-of-step shapes (queryPairs).
    // true: each capsule of `a` swept over the step against the triangles of `b`
    // (querySweptSegment), for needle edges that could cross a wall between steps.
    bool continuous = false;
};

// Structure of arrays, one entry per contact, valid until the next step().
struct Contacts {
    std::vector<std::int32_t> pair;        // index into CollisionWorld::pairs()
    std::vector<std::int32_t> primitiveA;  // in the pair's object a
    std::vector<std::int32_t> primitiveB;  // in the pair's object b
    std::vector<Vec3> point;               // mm: midpoint of the closest points (the crossing for swept contacts)
    std::vector<Vec3> normal;              // unit, from b towards a (swept: b's face normal at the toi)
    std::vector<double> depth;             // mm: radiusA + radiusB - core distance (0 for swept contacts)
    std::vector<double> timeOfImpact;      // fraction of the step, [0, 1]; 1 for discrete contacts
    std::vector<std::uint8_t> entering;    // swept contacts: 1 when a enters b's material through the face

    std::size_t size() const { return pair.size(); }
    void clear();
};

struct CollisionPair {
    int a = -1, b = -1;        // object indices; a == b for self-collision
    bool continuous = false;
};

class CollisionWorld {
public:
    // Returns the object's index. Throws DefinitionError for a duplicate or empty name
    // or primitives that do not fit the positions.
    int addObject(const CollisionObjectDef& def, std::span<const Vec3> positions);
    // Throws DefinitionError for unknown names, a == b, a continuous pair whose a
    // is not capsules or b not triangles, or a pair named twice.
    void addInteraction(const InteractionDef& def);

    int objectIndex(const std::string& name) const;  // -1 if unknown
    int objectCount() const { return static_cast<int>(objects_.size()); }
    const SphereTree& tree(int object) const { return objects_[object].tree; }
    // Interaction-table pairs first, in the order added, then one self pair per
    // object that asked, in object order. Rebuilt on each addObject/addInteraction.
    const std::vector<CollisionPair>& pairs() const { return pairs_; }

    // The object's positions for this step (the array must stay alive and
    // unchanged until step() returns).
    void setPositions(int object, std::span<const Vec3> positions);
    // The same, naming the nodes whose positions changed since the last step (a
    // relaxation solver's active region, a tool's vertices when it moved): only
    // their leaves and ancestors are refitted, and a continuous pair's motion bound
    // and previous positions are taken over them alone. Every node not listed must
    // be where it was at the last step. Both arrays must stay alive and unchanged
    // until step() returns; an empty list means nothing moved.
    void setPositions(int object, std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes);
    const Contacts& step();
    const Contacts& contacts() const { return contacts_; }

    // Of the last step: pairs whose bounding spheres overlapped (narrow phase run)
    // and trees that were rebuilt.
    int pairsNarrowTested() const { return narrowTested_; }
    int treesRebuilt() const { return rebuilt_; }

private:
    struct Object {
        CollisionObjectDef def;
        SphereTree tree;
        std::span<const Vec3> positions;
        std::vector<Vec3> previous;  // end-of-last-step positions, kept only for continuous pairs
        std::span<const std::int32_t> movedNodes;
        double motion = 0;           // mm, largest node displacement of this step (continuous pairs)
        bool moved = false;
        bool listed = false;         // movedNodes names the nodes that moved
        bool keepsPrevious = false;
    };
    void rebuildPairs();

    std::vector<Object> objects_;
    std::vector<InteractionDef> table_;
    std::vector<CollisionPair> pairs_;
    Contacts contacts_;
    std::vector<PairHit> pairHits_;
    std::vector<SweptHit> sweptHits_;
    int narrowTested_ = 0, rebuilt_ = 0;
};

}  // namespace simcore
