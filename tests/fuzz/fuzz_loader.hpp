// tests/fuzz/fuzz_loader.hpp - what both loader fuzzers check: any input gives either an error message
// or a valid mesh (indices in range, at most 65536 vertices, positions and normals in q2_14's
// [-1, 1]). Never a crash, a hang or unbounded memory.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/load.hpp"

namespace fuzz {

inline void check_mesh(const q3d::sim::host_mesh& m) {
    const std::size_t v = m.positions.size() / 3;
    if (v == 0 || v > 65536 || m.positions.size() % 3 != 0 || m.indices.empty() || m.indices.size() % 3 != 0)
        __builtin_trap();
    if (m.normals.size() != m.positions.size()) __builtin_trap();
    for (std::uint16_t i : m.indices)
        if (i >= v) __builtin_trap();
    for (std::int16_t c : m.positions)
        if (c < -16384 || c > 16384) __builtin_trap();
    for (std::int16_t c : m.normals)
        if (c < -16384 || c > 16384) __builtin_trap();
}

inline int load_and_check(const std::uint8_t* data, std::size_t size, q3d::sim::mesh_format format, const char* name) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    q3d::sim::host_mesh mesh;
    std::vector<std::string> warnings;
    std::string err;
    if (q3d::sim::load_mesh_data(text, format, name, mesh, warnings, err))
        check_mesh(mesh);
    else if (err.empty())
        __builtin_trap();  // a failure must say why
    return 0;
}

} // namespace fuzz
