#pragma once
// Small spring networks shared by the tissue tests.
#include <simcore/tissue/mass_spring.h>

#include <cmath>

namespace tissue_test {

inline simcore::StiffnessLaw law(double k0, double b = 0.0)
{
    simcore::StiffnessLaw l;
    l.kind = b > 0.0 ? simcore::StiffnessLaw::Kind::Exponential : simcore::StiffnessLaw::Kind::Constant;
    l.k0 = k0;
    l.stiffening = b;
    l.damageStrain = 0.3;
    l.failureStrain = 0.6;
    return l;
}

inline void addLink(simcore::MassSpringTemplate& m, int i, int j, std::uint16_t lawIndex, double scale = 1.0)
{
    m.links.push_back({i, j});
    m.restLengths.push_back((m.restPositions[i] - m.restPositions[j]).norm());
    m.linkLaw.push_back(lawIndex);
    m.linkScale.push_back(scale);
}

inline int addNode(simcore::MassSpringTemplate& m, const simcore::Vec3& p, double mass, double damping, bool fixed)
{
    m.restPositions.push_back(p);
    m.masses.push_back(mass);
    m.damping.push_back(damping);
    m.fixed.push_back(fixed ? 1 : 0);
    return static_cast<int>(m.restPositions.size()) - 1;
}

// A vertical chain hanging from node 0 (fixed) along -z: n free nodes of mass m,
// links of rest length l0 and stiffness k.
inline simcore::MassSpringTemplate hangingChain(int n, double m, double k, double l0)
{
    simcore::MassSpringTemplate t;
    t.laws = {law(k)};
    addNode(t, {0, 0, 0}, m, 0.0, true);
    for (int i = 1; i <= n; ++i) {
        addNode(t, {0, 0, -l0 * i}, m, 0.0, false);
        addLink(t, i - 1, i, 0);
    }
    return t;
}

// A small 3D network with two laws (one stiffening), non-uniform scales and masses,
// two fixed nodes: a triangular prism strip.
inline simcore::MassSpringTemplate prismStrip(int segments, double damping)
{
    simcore::MassSpringTemplate t;
    t.laws = {law(2.0e3), law(1.0e3, 4.0)};
    for (int s = 0; s <= segments; ++s)
        for (int c = 0; c < 3; ++c) {
            const double phi = 2.0944 * c + 0.3 * s;
            addNode(t, {1.0 * s, 0.6 * std::cos(phi), 0.6 * std::sin(phi)}, 1e-3 * (1.0 + 0.2 * c), damping,
                    s == 0 && c < 2);
        }
    for (int s = 0; s <= segments; ++s)
        for (int c = 0; c < 3; ++c) {
            const int a = 3 * s + c;
            addLink(t, a, 3 * s + (c + 1) % 3, 0, 1.0 + 0.1 * s);
            if (s < segments) {
                addLink(t, a, a + 3, 1, 1.0 + 0.05 * c);
                addLink(t, a, 3 * (s + 1) + (c + 1) % 3, 1);
            }
        }
    return t;
}

}  // namespace tissue_test
