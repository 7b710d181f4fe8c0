// FCL 0.7 engines of the collision benchmark: BVHModel<AABB> and BVHModel<OBBRSS>
// for the vessels and forceps (refitted through beginUpdateModel / updateSubModel /
// endUpdateModel), one Capsule object per thread segment (its length and pose set
// every step) in a DynamicAABBTree manager for self-contact, spheres for the grasp
// balls and zero-radius capsules for the needle edges. FCL has no continuous query
// for deforming meshes (its continuousCollide moves rigid objects), so the swept
// phase is not run on FCL, nor the closest-distance phase on AABB trees (FCL
// implements no distance query for them).
#include "bench_collision_engine.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <type_traits>

namespace microsim::bench::collision {

namespace {

constexpr std::size_t kMaxContacts = 10'000'000;

template <class BV>
class FclEngine final : public Engine {
    using Model = fcl::BVHModel<BV>;

public:
    FclEngine(const Scene& s, const char* name) : name_(name)
    {
        std::vector<fcl::Triangle> vt, ft;
        for (const auto& t : s.vesselTriangles) vt.emplace_back(t[0], t[1], t[2]);
        for (const auto& t : s.forcepsTriangles) ft.emplace_back(t[0], t[1], t[2]);
        const std::vector<Vec3>* vpos[2] = {&s.posA, &s.posB};
        for (int v = 0; v < 2; ++v) {
            vessel_[v] = makeModel(*vpos[v], vt);
            vesselObj_[v] = std::make_unique<fcl::CollisionObjectd>(vessel_[v]);
        }
        for (int f = 0; f < 2; ++f) {
            forceps_[f] = makeModel(s.forceps[f], ft);
            forcepsObj_[f] = std::make_unique<fcl::CollisionObjectd>(forceps_[f]);
        }
        const int segs = static_cast<int>(s.thread.size()) - 1;
        for (int i = 0; i < segs; ++i) {
            auto cap = std::make_shared<fcl::Capsuled>(Scene::threadRadius, 1.0);
            threadCaps_.push_back(cap);
            threadObj_.push_back(std::make_unique<fcl::CollisionObjectd>(cap));
            threadObj_.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
        }
        for (std::size_t i = 0; i + 1 < s.needle.size(); ++i) {
            auto cap = std::make_shared<fcl::Capsuled>(0.0, 1.0);
            needleCaps_.push_back(cap);
            needleObj_.push_back(std::make_unique<fcl::CollisionObjectd>(cap));
        }
        for (int f = 0; f < 2; ++f) graspObj_[f] = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(Scene::graspRadius));
        tipObj_ = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(0.0));
        setCapsules(s.thread, threadCaps_, threadObj_);
        for (auto& o : threadObj_) manager_.registerObject(o.get());
        manager_.setup();
        request_.num_max_contacts = kMaxContacts;
        request_.enable_contact = false;
    }

    const char* name() const override { return name_; }
    // FCL 0.7 registers no BVH distance for AABB trees ("AABB distance not implemented").
    bool supports(int phase) const override
    {
        return phase != Swept && !(phase == Closest && std::is_same_v<BV, fcl::AABBd>);
    }

    long run(int phase, const Scene& s, double& closest) override
    {
        const std::vector<Vec3>* vpos[2] = {&s.posA, &s.posB};
        long n = 0;
        switch (phase) {
        case Refit:
            for (int v = 0; v < 2; ++v) refitModel(*vessel_[v], *vpos[v], *vesselObj_[v]);
            for (int f = 0; f < 2; ++f) refitModel(*forceps_[f], s.forceps[f], *forcepsObj_[f]);
            setCapsules(s.thread, threadCaps_, threadObj_);
            manager_.update();
            return 0;
        case Grasp:
            for (int f = 0; f < 2; ++f) {
                graspObj_[f]->setTransform(fcl::Transform3d(Eigen::Translation3d(s.tip[f])));
                graspObj_[f]->computeAABB();
                for (int v = 0; v < 2; ++v) n += collideCount(graspObj_[f].get(), vesselObj_[v].get());
            }
            return n;
        case Pierce:
            setCapsules(s.needle, needleCaps_, needleObj_);
            for (auto& o : needleObj_)
                for (int v = 0; v < 2; ++v) n += collideCount(o.get(), vesselObj_[v].get());
            return n;
        case ThreadSelf: {
            SelfData data{this, 0};
            manager_.collide(&data, &FclEngine::selfCallback);
            return data.count;
        }
        case ThreadVessel:
            for (auto& o : threadObj_)
                for (int v = 0; v < 2; ++v) n += collideCount(o.get(), vesselObj_[v].get());
            return n;
        case ThreadJaw:
            for (auto& o : threadObj_)
                for (int f = 0; f < 2; ++f) n += collideCount(o.get(), forcepsObj_[f].get());
            return n;
        case Prodding:
            for (int f = 0; f < 2; ++f)
                for (int v = 0; v < 2; ++v) n += collideCount(forcepsObj_[f].get(), vesselObj_[v].get());
            return n;
        case Closest: {
            closest = 0;
            tipObj_->setTransform(fcl::Transform3d(Eigen::Translation3d(s.needle[0])));
            tipObj_->computeAABB();
            for (int v = 0; v < 2; ++v) {
                fcl::DistanceRequestd req;
                fcl::DistanceResultd res;
                // mesh first: FCL registers BVH-shape distance, not shape-BVH
                fcl::distance(vesselObj_[v].get(), tipObj_.get(), req, res);
                closest += res.min_distance;
                ++n;
            }
            return n;
        }
        default: return -1;
        }
    }

private:
    struct SelfData {
        FclEngine* engine;
        long count;
    };

    static bool selfCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata)
    {
        auto* d = static_cast<SelfData*>(cdata);
        const auto i = reinterpret_cast<std::intptr_t>(a->getUserData());
        const auto j = reinterpret_cast<std::intptr_t>(b->getUserData());
        if (std::abs(i - j) <= 1) return false;  // adjacent segments share a node
        d->count += d->engine->collideCount(a, b);
        return false;  // keep going
    }

    long collideCount(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b)
    {
        result_.clear();
        fcl::collide(a, b, request_, result_);
        return static_cast<long>(result_.numContacts());
    }

    static std::shared_ptr<Model> makeModel(const std::vector<Vec3>& pts, const std::vector<fcl::Triangle>& tris)
    {
        auto m = std::make_shared<Model>();
        m->beginModel(static_cast<int>(tris.size()), static_cast<int>(pts.size()));
        m->addSubModel(pts, tris);
        m->endModel();
        return m;
    }

    static void refitModel(Model& m, const std::vector<Vec3>& pts, fcl::CollisionObjectd& obj)
    {
        m.beginUpdateModel();
        m.updateSubModel(pts);
        m.endUpdateModel(true, !std::is_same_v<BV, fcl::OBBRSSd>);
        m.computeLocalAABB();
        obj.computeAABB();
    }

    // A capsule per segment: FCL's capsule is centred on its origin along z.
    static void setCapsules(const std::vector<Vec3>& nodes, std::vector<std::shared_ptr<fcl::Capsuled>>& caps,
                            std::vector<std::unique_ptr<fcl::CollisionObjectd>>& objs)
    {
        for (std::size_t i = 0; i < caps.size(); ++i) {
            const Vec3 d = nodes[i + 1] - nodes[i];
            caps[i]->lz = d.norm();
            caps[i]->computeLocalAABB();
            fcl::Transform3d T = fcl::Transform3d::Identity();
            T.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
            T.translation() = 0.5 * (nodes[i] + nodes[i + 1]);
            objs[i]->setTransform(T);
            objs[i]->computeAABB();
        }
    }

    const char* name_;
    std::shared_ptr<Model> vessel_[2], forceps_[2];
    std::unique_ptr<fcl::CollisionObjectd> vesselObj_[2], forcepsObj_[2], graspObj_[2], tipObj_;
    std::vector<std::shared_ptr<fcl::Capsuled>> threadCaps_, needleCaps_;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> threadObj_, needleObj_;
    fcl::DynamicAABBTreeCollisionManagerd manager_;
    fcl::CollisionRequestd request_;
    fcl::CollisionResultd result_;
};

}  // namespace

std::unique_ptr<Engine> makeFclAabbEngine(const Scene& scene)
{
    return std::make_unique<FclEngine<fcl::AABBd>>(scene, "fcl-aabb");
}
std::unique_ptr<Engine> makeFclObbrssEngine(const Scene& scene)
{
    return std::make_unique<FclEngine<fcl::OBBRSSd>>(scene, "fcl-obbrss");
}

}  // namespace microsim::bench::collision
