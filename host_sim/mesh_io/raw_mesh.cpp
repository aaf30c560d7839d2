// host_sim/mesh_io/raw_mesh.cpp - message formatting shared by the loaders.
#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

std::string located(const std::string& name, std::size_t line, const std::string& reason) {
    if (line == 0) return name + ": " + reason;
    return name + ":" + std::to_string(line) + ": " + reason;
}

} // namespace q3d::sim
