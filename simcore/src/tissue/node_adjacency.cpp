#include <simcore/tissue/node_adjacency.h>

namespace simcore {

NodeAdjacency buildNodeAdjacency(const MassSpringTemplate& mesh)
{
    const std::size_t n = mesh.nodeCount();
    NodeAdjacency adj;
    adj.start.assign(n + 1, 0);
    for (const auto& l : mesh.links) {
        ++adj.start[l[0] + 1];
        ++adj.start[l[1] + 1];
    }
    for (std::size_t a = 0; a < n; ++a) adj.start[a + 1] += adj.start[a];
    adj.node.resize(adj.start[n]);
    adj.link.resize(adj.start[n]);
    std::vector<int> fill(adj.start.begin(), adj.start.end() - 1);
    for (std::size_t l = 0; l < mesh.linkCount(); ++l) {
        const int a = mesh.links[l][0], b = mesh.links[l][1];
        adj.node[fill[a]] = b;
        adj.link[fill[a]++] = static_cast<int>(l);
        adj.node[fill[b]] = a;
        adj.link[fill[b]++] = static_cast<int>(l);
    }
    return adj;
}

}  // namespace simcore
