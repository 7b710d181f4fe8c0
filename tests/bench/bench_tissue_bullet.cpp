#include "bench_tissue_bullet.h"

#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>

namespace microsim::bench::tissue {

struct BulletPeer::Impl {
    const Scenario* sc = nullptr;
    btSoftBodyWorldInfo info;
    std::unique_ptr<btSoftBody> body;
    std::vector<btScalar> mass;
    static constexpr double dt = 1.0 / 300.0;  // s per substep (10 per 30 Hz frame)
};

BulletPeer::BulletPeer(const Scenario& sc) : d(std::make_unique<Impl>())
{
    d->sc = &sc;
    d->info.m_gravity = btVector3(0, 0, -9810);  // mm/s^2
    d->info.air_density = 0;
    d->info.water_density = 0;
    d->info.m_sparsesdf.Initialize();
    reset();
}

BulletPeer::~BulletPeer() = default;

void BulletPeer::rebind(const Scenario& sc) { d->sc = &sc; }

void BulletPeer::reset()
{
    const auto& m = d->sc->vessel.mesh;
    const int n = static_cast<int>(m.nodeCount());
    std::vector<btVector3> x(n);
    d->mass.resize(n);
    for (int i = 0; i < n; ++i) {
        x[i] = btVector3(btScalar(m.restPositions[i].x()), btScalar(m.restPositions[i].y()), btScalar(m.restPositions[i].z()));
        d->mass[i] = m.fixed[i] ? 0 : btScalar(m.masses[i]);
    }
    d->body = std::make_unique<btSoftBody>(&d->info, n, x.data(), d->mass.data());
    btSoftBody::Material* mat = d->body->appendMaterial();
    mat->m_kLST = 1.0;  // Bullet's links are position constraints: full stiffness
    for (const auto& l : m.links) d->body->appendLink(l[0], l[1], mat, false);
    d->body->m_cfg.piterations = 4;
    d->body->m_cfg.kDP = 0.2;  // strong damping: the scene is quasi-static
    d->body->m_cfg.collisions = 0;
}

void BulletPeer::apply(int frame)
{
    simcore::MassSpringState s = simcore::restState(d->sc->vessel.mesh);
    d->sc->apply(s, frame);
    for (std::size_t i = 0; i < s.held.size(); ++i)
        if (s.held[i]) {
            auto& node = d->body->m_nodes[int(i)];
            if (node.m_im != 0) d->body->setMass(int(i), 0);
            const btVector3 p(btScalar(s.positions[i].x()), btScalar(s.positions[i].y()), btScalar(s.positions[i].z()));
            node.m_x = p;
            node.m_q = p;
            node.m_v.setZero();
        }
}

void BulletPeer::step()
{
    d->body->predictMotion(btScalar(Impl::dt));
    d->body->solveConstraints();
    d->body->integrateMotion();
}

void BulletPeer::positions(std::vector<simcore::Vec3>& out) const
{
    out.resize(d->body->m_nodes.size());
    for (int i = 0; i < d->body->m_nodes.size(); ++i) {
        const btVector3& p = d->body->m_nodes[i].m_x;
        out[i] = simcore::Vec3(p.x(), p.y(), p.z());
    }
}

int BulletPeer::iterationsPerStep() const { return d->body->m_cfg.piterations; }

}  // namespace microsim::bench::tissue
