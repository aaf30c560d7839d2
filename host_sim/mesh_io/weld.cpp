// host_sim/mesh_io/weld.cpp - exact vertex welding with an open-addressing hash table.
#include "mesh_io/weld.hpp"

#include <cstring>

namespace q3d::sim {

namespace {

std::uint64_t bits(double d) {
    if (d == 0) d = 0;  // -0 and +0 weld
    std::uint64_t u = 0;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

std::uint64_t mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

std::uint64_t hash_of(const raw_vec3& p) { return mix(bits(p.x) ^ mix(bits(p.y) ^ mix(bits(p.z)))); }

bool same(const raw_vec3& a, const raw_vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

} // namespace

vertex_welder::vertex_welder(std::vector<raw_vec3>& positions) : positions_(positions) {
    std::size_t size = 1024;
    while (size < positions_.size() * 2 + 2) size *= 2;
    rebuild(size);
}

// Re-insert every position into a table of `size` slots (a power of two).
void vertex_welder::rebuild(std::size_t size) {
    table_.assign(size, -1);
    mask_ = size - 1;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        std::size_t h = hash_of(positions_[i]) & mask_;
        while (table_[h] >= 0) h = (h + 1) & mask_;
        table_[h] = static_cast<std::int64_t>(i);
    }
}

std::uint32_t vertex_welder::add(const raw_vec3& p) {
    std::size_t h = hash_of(p) & mask_;
    while (table_[h] >= 0) {
        const std::size_t i = static_cast<std::size_t>(table_[h]);
        if (same(positions_[i], p)) return static_cast<std::uint32_t>(i);
        h = (h + 1) & mask_;
    }
    table_[h] = static_cast<std::int64_t>(positions_.size());
    positions_.push_back(p);
    if (positions_.size() * 2 > table_.size()) rebuild(table_.size() * 2);
    return static_cast<std::uint32_t>(positions_.size() - 1);
}

} // namespace q3d::sim
