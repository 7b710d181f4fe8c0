#include <simcore/definition_error.h>
#include <simcore/tissue/mass_spring.h>

#include <cmath>

namespace simcore {

MassSpringState restState(const MassSpringTemplate& mesh)
{
    MassSpringState s;
    s.positions = mesh.restPositions;
    s.velocities.assign(mesh.nodeCount(), Vec3::Zero());
    s.held.assign(mesh.nodeCount(), 0);
    s.broken.assign(mesh.linkCount(), 0);
    s.overStrained.assign(mesh.linkCount(), 0);
    return s;
}

void validate(const MassSpringTemplate& mesh)
{
    const auto n = static_cast<std::int64_t>(mesh.nodeCount());
    if (mesh.masses.size() != mesh.nodeCount() || mesh.damping.size() != mesh.nodeCount()
        || mesh.fixed.size() != mesh.nodeCount())
        throw DefinitionError("MassSpringTemplate", "per-node arrays differ in length");
    if (mesh.restLengths.size() != mesh.linkCount() || mesh.linkLaw.size() != mesh.linkCount()
        || mesh.linkScale.size() != mesh.linkCount())
        throw DefinitionError("MassSpringTemplate", "per-link arrays differ in length");
    if (!mesh.grid.empty() && mesh.grid.nodeCount() != mesh.nodeCount())
        throw DefinitionError("MassSpringTemplate.grid", "covers " + std::to_string(mesh.grid.nodeCount())
                                                             + " nodes, the mesh has " + std::to_string(mesh.nodeCount()));
    for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
        if (!(mesh.masses[i] > 0.0) || !std::isfinite(mesh.masses[i]))
            throw DefinitionError("MassSpringTemplate.masses[" + std::to_string(i) + "]",
                                  "must be positive and finite, got " + std::to_string(mesh.masses[i]));
        if (!mesh.restPositions[i].allFinite())
            throw DefinitionError("MassSpringTemplate.restPositions[" + std::to_string(i) + "]", "not finite");
    }
    for (std::size_t l = 0; l < mesh.linkCount(); ++l) {
        const auto [i, j] = mesh.links[l];
        const std::string field = "MassSpringTemplate.links[" + std::to_string(l) + "]";
        if (i < 0 || j < 0 || i >= n || j >= n)
            throw DefinitionError(field, "refers to a missing node (" + std::to_string(i) + ", "
                                             + std::to_string(j) + "; " + std::to_string(n) + " nodes)");
        if (i == j)
            throw DefinitionError(field, "joins node " + std::to_string(i) + " to itself");
        if (!(mesh.restLengths[l] > 1e-12))
            throw DefinitionError(field, "has zero rest length");
        if (!(mesh.linkScale[l] > 0.0) || !std::isfinite(mesh.linkScale[l]))
            throw DefinitionError("MassSpringTemplate.linkScale[" + std::to_string(l) + "]",
                                  "must be positive and finite, got " + std::to_string(mesh.linkScale[l]));
        if (mesh.linkLaw[l] >= mesh.laws.size())
            throw DefinitionError(field, "uses missing stiffness law " + std::to_string(mesh.linkLaw[l]));
    }
    for (std::size_t k = 0; k < mesh.laws.size(); ++k) {
        const auto& law = mesh.laws[k];
        const std::string field = "MassSpringTemplate.laws[" + std::to_string(k) + "]";
        if (!(law.k0 > 0.0) || !std::isfinite(law.k0))
            throw DefinitionError(field + ".k0", "must be positive and finite, got " + std::to_string(law.k0));
        if (law.stiffening < 0.0 || !std::isfinite(law.stiffening))
            throw DefinitionError(field + ".stiffening", "must be >= 0, got " + std::to_string(law.stiffening));
        if (!(law.failureStrain > law.damageStrain))
            throw DefinitionError(field + ".failureStrain", "must exceed damageStrain");
    }
    for (std::size_t i = 0; i < mesh.nodeCount(); ++i)
        if (mesh.damping[i] < 0.0 || !std::isfinite(mesh.damping[i]))
            throw DefinitionError("MassSpringTemplate.damping[" + std::to_string(i) + "]", "must be >= 0 and finite");
    if (mesh.triangleTags.size() != mesh.triangles.size())
        throw DefinitionError("MassSpringTemplate.triangleTags", "differs in length from triangles");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (auto v : mesh.triangles[t])
            if (v < 0 || v >= n)
                throw DefinitionError("MassSpringTemplate.triangles[" + std::to_string(t) + "]",
                                      "refers to a missing node " + std::to_string(v));
}

}  // namespace simcore
