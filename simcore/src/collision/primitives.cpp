#include <simcore/collision/primitives.h>
#include <simcore/definition_error.h>

#include <string>

namespace simcore {

PrimitiveList trianglePrimitives(const std::vector<std::array<std::int32_t, 3>>& triangles, double radius_mm)
{
    PrimitiveList p;
    p.kind = PrimitiveKind::Triangle;
    p.nodes = triangles;
    p.radius_mm = radius_mm;
    return p;
}

PrimitiveList capsulePrimitives(const std::vector<std::array<std::int32_t, 2>>& segments, double radius_mm)
{
    PrimitiveList p;
    p.kind = PrimitiveKind::Capsule;
    p.radius_mm = radius_mm;
    p.nodes.reserve(segments.size());
    for (const auto& s : segments) p.nodes.push_back({s[0], s[1], s[1]});
    return p;
}

PrimitiveList polylineCapsules(int nodeCount, double radius_mm, int firstNode)
{
    PrimitiveList p;
    p.kind = PrimitiveKind::Capsule;
    p.radius_mm = radius_mm;
    for (int i = 0; i + 1 < nodeCount; ++i) p.nodes.push_back({firstNode + i, firstNode + i + 1, firstNode + i + 1});
    return p;
}

PrimitiveList pointPrimitives(const std::vector<std::int32_t>& nodes, double radius_mm)
{
    PrimitiveList p;
    p.kind = PrimitiveKind::Point;
    p.radius_mm = radius_mm;
    p.nodes.reserve(nodes.size());
    for (const auto n : nodes) p.nodes.push_back({n, n, n});
    return p;
}

void validate(const PrimitiveList& primitives, std::size_t nodeCount)
{
    if (!(primitives.radius_mm >= 0))
        throw DefinitionError("PrimitiveList.radius_mm", "must be >= 0, got " + std::to_string(primitives.radius_mm));
    const int used = primitives.nodesPerPrimitive();
    for (std::size_t i = 0; i < primitives.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const auto n = primitives.nodes[i][k];
            if (n < 0 || static_cast<std::size_t>(n) >= nodeCount)
                throw DefinitionError("PrimitiveList.nodes",
                                      "primitive " + std::to_string(i) + " names node " + std::to_string(n)
                                          + ", outside [0, " + std::to_string(nodeCount) + ")");
            if (k >= used && n != primitives.nodes[i][used - 1])
                throw DefinitionError("PrimitiveList.nodes", "primitive " + std::to_string(i)
                                          + ": unused slots must repeat the last used node index");
        }
}

}  // namespace simcore
