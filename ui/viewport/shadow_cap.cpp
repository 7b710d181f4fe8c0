#include "shadow_cap.h"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <utility>

namespace ui::viewport {

std::vector<std::uint32_t> boundaryCaps(const std::vector<std::uint32_t>& triangles)
{
    // An edge is on the boundary if only one triangle has it (in either direction).
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    auto undirected = [](std::uint32_t a, std::uint32_t b) { return std::pair{std::min(a, b), std::max(a, b)}; };
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int e = 0; e < 3; ++e) ++uses[undirected(triangles[t + e], triangles[t + (e + 1) % 3])];
    std::unordered_map<std::uint32_t, std::uint32_t> next;  // along the boundary, as the triangles run
    bool manifold = true;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = triangles[t + e], b = triangles[t + (e + 1) % 3];
            if (uses[undirected(a, b)] != 1) continue;
            manifold &= next.emplace(a, b).second;  // two boundary edges leaving one node: ambiguous
        }
    std::vector<std::uint32_t> caps;
    if (!manifold) return caps;
    std::unordered_map<std::uint32_t, bool> visited;
    std::vector<std::uint32_t> loop;
    for (const auto& [start, ignored] : next) {
        if (visited[start]) continue;
        loop.clear();
        std::uint32_t at = start;
        bool closed = false;
        while (!visited[at]) {
            visited[at] = true;
            loop.push_back(at);
            const auto it = next.find(at);
            if (it == next.end()) break;
            at = it->second;
            if (at == start) {
                closed = true;
                break;
            }
        }
        if (!closed || loop.size() < 3) continue;
        for (std::size_t i = 1; i + 1 < loop.size(); ++i) caps.insert(caps.end(), {loop[0], loop[i], loop[i + 1]});
    }
    return caps;
}

}  // namespace ui::viewport
