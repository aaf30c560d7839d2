// host_sim/mesh_io/closed.cpp - see closed.hpp.
#include "mesh_io/closed.hpp"

#include <cstdint>
#include <map>
#include <utility>

namespace q3d::sim {

namespace {

// A position as one key (three q2_14 values).
std::uint64_t position_key(const host_mesh& m, std::uint16_t v) {
    const std::size_t i = std::size_t(v) * 3;
    auto u = [&](std::size_t c) { return std::uint64_t(std::uint16_t(m.positions[i + c])); };
    return (u(0) << 32) | (u(1) << 16) | u(2);
}

} // namespace

bool is_closed(const host_mesh& m) {
    // Directed edge (from, to) -> use count.
    std::map<std::pair<std::uint64_t, std::uint64_t>, int> edges;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const std::uint64_t k[3] = {position_key(m, m.indices[t]), position_key(m, m.indices[t + 1]),
                                    position_key(m, m.indices[t + 2])};
        if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;
        for (int e = 0; e < 3; ++e) ++edges[{k[e], k[(e + 1) % 3]}];
    }
    if (edges.empty()) return false;
    for (const auto& [edge, count] : edges) {
        const auto back = edges.find({edge.second, edge.first});
        if (count != 1 || back == edges.end() || back->second != 1) return false;
    }
    return true;
}

} // namespace q3d::sim
