#include <simcore/collision/collision_world.h>
#include <simcore/definition_error.h>

#include <algorithm>

namespace simcore {

void Contacts::clear()
{
    pair.clear();
    primitiveA.clear();
    primitiveB.clear();
    point.clear();
    normal.clear();
    depth.clear();
    timeOfImpact.clear();
    entering.clear();
}

int CollisionWorld::addObject(const CollisionObjectDef& def, std::span<const Vec3> positions)
{
    if (def.name.empty()) throw DefinitionError("CollisionObjectDef.name", "must not be empty");
    if (objectIndex(def.name) >= 0) throw DefinitionError("CollisionObjectDef.name", "'" + def.name + "' is already in the world");
    Object o;
    o.def = def;
    o.tree = SphereTree(def.primitives, positions, def.tree);
    o.positions = positions;
    objects_.push_back(std::move(o));
    rebuildPairs();
    return objectCount() - 1;
}

void CollisionWorld::addInteraction(const InteractionDef& def)
{
    const int a = objectIndex(def.a), b = objectIndex(def.b);
    if (a < 0) throw DefinitionError("InteractionDef.a", "no object named '" + def.a + "'");
    if (b < 0) throw DefinitionError("InteractionDef.b", "no object named '" + def.b + "'");
    if (a == b) throw DefinitionError("InteractionDef.b", "'" + def.a + "' against itself: set CollisionObjectDef.selfCollision");
    for (const auto& t : table_)
        if ((t.a == def.a && t.b == def.b) || (t.a == def.b && t.b == def.a))
            throw DefinitionError("InteractionDef", "pair '" + def.a + "'-'" + def.b + "' is already in the table");
    if (def.continuous) {
        if (objects_[a].def.primitives.kind != PrimitiveKind::Capsule)
            throw DefinitionError("InteractionDef.a", "a continuous pair sweeps capsules: '" + def.a + "' has none");
        if (objects_[b].def.primitives.kind != PrimitiveKind::Triangle)
            throw DefinitionError("InteractionDef.b", "a continuous pair sweeps against triangles: '" + def.b + "' has none");
        for (int o : {a, b}) {
            objects_[o].keepsPrevious = true;
            objects_[o].previous.assign(objects_[o].positions.begin(), objects_[o].positions.end());
        }
    }
    table_.push_back(def);
    rebuildPairs();
}

void CollisionWorld::rebuildPairs()
{
    pairs_.clear();
    for (const auto& t : table_) pairs_.push_back({objectIndex(t.a), objectIndex(t.b), t.continuous});
    for (int i = 0; i < objectCount(); ++i)
        if (objects_[i].def.selfCollision) pairs_.push_back({i, i, false});
}

int CollisionWorld::objectIndex(const std::string& name) const
{
    for (int i = 0; i < objectCount(); ++i)
        if (objects_[i].def.name == name) return i;
    return -1;
}

void CollisionWorld::setPositions(int object, std::span<const Vec3> positions)
{
    Object& o = objects_.at(object);
    if (positions.size() != o.positions.size())
        throw DefinitionError("CollisionWorld.setPositions", "object '" + o.def.name + "' was added with "
                                  + std::to_string(o.positions.size()) + " positions, got " + std::to_string(positions.size()));
    o.positions = positions;
    o.moved = true;
    o.listed = false;
}

void CollisionWorld::setPositions(int object, std::span<const Vec3> positions, std::span<const std::int32_t> movedNodes)
{
    setPositions(object, positions);
    Object& o = objects_[object];
    const auto n = static_cast<std::int32_t>(o.positions.size());
    for (const auto v : movedNodes)
        if (v < 0 || v >= n)
            throw DefinitionError("CollisionWorld.setPositions", "object '" + o.def.name + "': moved node "
                                      + std::to_string(v) + " outside [0, " + std::to_string(n) + ")");
    o.movedNodes = movedNodes;
    o.listed = true;
}

const Contacts& CollisionWorld::step()
{
    contacts_.clear();
    narrowTested_ = 0;
    rebuilt_ = 0;
    for (auto& o : objects_) {
        o.motion = 0;
        if (!o.moved) continue;
        rebuilt_ += (o.listed ? o.tree.update(o.positions, o.movedNodes) : o.tree.update(o.positions)) ? 1 : 0;
        if (o.keepsPrevious)
            o.motion = o.listed ? maxDisplacement(o.previous, o.positions, o.movedNodes) : maxDisplacement(o.previous, o.positions);
    }

    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
        const CollisionPair& cp = pairs_[p];
        Object& A = objects_[cp.a];
        Object& B = objects_[cp.b];
        if (A.tree.nodeCount() == 0 || B.tree.nodeCount() == 0) continue;
        if (cp.continuous) {
            // Broad phase over the step: both objects' spheres grown by their motion.
            const double grow = A.motion + B.motion;
            const double reach = A.tree.bounds().radius + B.tree.bounds().radius + grow;
            if ((A.tree.bounds().center - B.tree.bounds().center).squaredNorm() > reach * reach) continue;
            ++narrowTested_;
            const auto& caps = A.def.primitives;
            for (int s = 0; s < static_cast<int>(caps.size()); ++s) {
                const auto& n = caps.nodes[s];
                sweptHits_.clear();
                querySweptSegment(B.tree, B.previous, B.positions, B.motion, A.previous[n[0]], A.previous[n[1]],
                                  A.positions[n[0]], A.positions[n[1]], sweptHits_);
                for (const auto& h : sweptHits_) {
                    const auto& t = B.def.primitives.nodes[h.triangle];
                    auto at = [&](int k) { return B.previous[t[k]] + h.toi * (B.positions[t[k]] - B.previous[t[k]]); };
                    Vec3 nrm = (at(1) - at(0)).cross(at(2) - at(0));
                    if (nrm.squaredNorm() > 0) nrm.normalize();
                    contacts_.pair.push_back(p);
                    contacts_.primitiveA.push_back(s);
                    contacts_.primitiveB.push_back(h.triangle);
                    contacts_.point.push_back(h.point);
                    contacts_.normal.push_back(nrm);
                    contacts_.depth.push_back(0.0);
                    contacts_.timeOfImpact.push_back(h.toi);
                    contacts_.entering.push_back(h.entering ? 1 : 0);
                }
            }
            continue;
        }
        const Sphere& sa = A.tree.bounds();
        const Sphere& sb = B.tree.bounds();
        if (cp.a != cp.b) {
            const double reach = sa.radius + sb.radius;
            if ((sa.center - sb.center).squaredNorm() > reach * reach) continue;
        }
        ++narrowTested_;
        pairHits_.clear();
        if (cp.a == cp.b) querySelf(A.tree, A.positions, pairHits_);
        else queryPairs(A.tree, A.positions, B.tree, B.positions, pairHits_);
        for (const auto& h : pairHits_) {
            contacts_.pair.push_back(p);
            contacts_.primitiveA.push_back(h.a);
            contacts_.primitiveB.push_back(h.b);
            contacts_.point.push_back(0.5 * (h.onA + h.onB));
            contacts_.normal.push_back(h.normal);
            contacts_.depth.push_back(h.depth);
            contacts_.timeOfImpact.push_back(1.0);
            contacts_.entering.push_back(0);
        }
    }
    for (auto& o : objects_) {
        if (o.keepsPrevious && o.moved) {
            if (o.listed)
                for (const auto v : o.movedNodes) o.previous[v] = o.positions[v];
            else
                o.previous.assign(o.positions.begin(), o.positions.end());
        }
        o.moved = false;
        o.listed = false;
        o.movedNodes = {};
    }
    return contacts_;
}

}  // namespace simcore
