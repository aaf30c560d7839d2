// host_sim/mesh_io/weld.hpp - merge vertices with identical coordinates (STL stores each triangle's
// corners separately).
#pragma once
#include <cstdint>
#include <vector>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

// Collects corners into unique positions: add() returns the index of the position (new or existing).
// Bit-exact comparison (+0 and -0 are the same point).
class vertex_welder {
public:
    explicit vertex_welder(std::vector<raw_vec3>& positions);
    std::uint32_t add(const raw_vec3& p);

private:
    std::vector<raw_vec3>& positions_;
    std::vector<std::int64_t> table_;  // open addressing: index into positions_, -1 empty
    std::size_t mask_ = 0;
    void rebuild(std::size_t size);
};

} // namespace q3d::sim
