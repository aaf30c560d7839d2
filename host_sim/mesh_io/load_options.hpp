// host_sim/mesh_io/load_options.hpp - how a mesh file becomes a host_mesh: which meshes of a scene,
// the normals' crease angle and the simplifier's targets.
#pragma once
#include <cstddef>

namespace q3d::sim {

enum class mesh_selection {
    all,   // every mesh of the scene, each moved by its node's transform, as one mesh
    first  // the first mesh met walking the node tree (with its node's transform)
};

enum class mesh_loader {
    automatic,  // OBJ and STL through the built-in parsers (line-numbered errors), the rest through assimp
    assimp      // every format through assimp
};

struct mesh_load_options {
    mesh_selection meshes = mesh_selection::all;
    mesh_loader loader = mesh_loader::automatic;
    // Computed normals: 0 smooths across every edge (the default); 1..179 keeps an edge sharp (a vertex
    // per side) when its faces' normals differ by more than this many degrees. Files' own normals are
    // kept as they are.
    double crease_degrees = 0;
    // The simplifier (simplify.hpp): at most this many triangles (0: no limit) ...
    std::size_t max_triangles = 0;
    // ... and at most this deviation, as a fraction of the model's size (0: no bound; with
    // max_triangles 0 too, no simplification unless the 16-bit vertex budget needs it).
    double max_error = 0;
};

} // namespace q3d::sim
