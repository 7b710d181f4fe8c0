#pragma once
// Node -> (neighbour, link) adjacency of a mass-spring template in compressed rows,
// shared by the solvers that walk a node's links (relaxation sweeps, local smoothing).
#include <simcore/tissue/mass_spring.h>

#include <vector>

namespace simcore {

struct NodeAdjacency {
    std::vector<int> start;  // node a's entries are [start[a], start[a + 1])
    std::vector<int> node;   // neighbour of each entry
    std::vector<int> link;   // link of each entry

    int begin(int a) const { return start[a]; }
    int end(int a) const { return start[a + 1]; }
};

// Every link appears twice (once from each end), in link order per node.
NodeAdjacency buildNodeAdjacency(const MassSpringTemplate& mesh);

}  // namespace simcore
