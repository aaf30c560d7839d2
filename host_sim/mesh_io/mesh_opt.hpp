// host_sim/mesh_io/mesh_opt.hpp - meshoptimizer on fitted meshes: error-bounded simplification, vertex
// cache and fetch ordering, and the nested levels of detail meshc writes.
//
// Errors are meshoptimizer's: the largest deviation of the simplified surface, as a fraction of the
// mesh's extent (meshopt_simplify's relative error). Simplification keeps a subset of the vertices with
// their positions, normals and colours unchanged; only the triangles change.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// Triangles (3 indices each, into `xyz`: 3 floats a vertex) simplified to at most `max_triangles`
// (0: no count target) and at most `max_error` (0: no bound; at least one of the two must be set).
// `result_error` gets the simplifier's error. The simplifier stops early where it would exceed the error
// or cannot collapse further, so the result may hold more than `max_triangles`.
std::vector<std::uint32_t> simplify_triangles(const std::vector<float>& xyz, const std::vector<std::uint32_t>& triangles,
                                              std::size_t max_triangles, double max_error, double& result_error);

struct simplify_report {
    std::size_t triangles_before = 0, triangles_after = 0;
    std::size_t vertices_before = 0, vertices_after = 0;
    double error = 0;  // relative to the extent
};

// The triangles of `in` simplified (same vertex numbering, so a render with them frames like `in`).
std::vector<std::uint16_t> simplified_indices(const host_mesh& in, std::size_t max_triangles, double max_error,
                                              double& result_error);

// Removes the vertices no triangle uses (the others keep their order).
void drop_unused_vertices(host_mesh& mesh);

// `in` simplified into `out` (simplified_indices, then drop_unused_vertices).
void simplify_mesh(const host_mesh& in, std::size_t max_triangles, double max_error, host_mesh& out,
                   simplify_report& report);

// Reorders triangles for the post-transform vertex cache (meshopt_optimizeVertexCache) and vertices by
// first use (meshopt_optimizeVertexFetch). The same surface; only the order changes.
void order_for_vertex_cache(host_mesh& mesh);

// Levels of detail sharing one vertex array: level 0 is `full`; level k is level k-1 simplified to a
// quarter of its triangles (the triangle count that keeps the triangles' size in pixels when the
// projected size halves); a level the simplifier would leave without triangles repeats the previous
// one. Vertices are ordered coarsest level first, so level k uses the first
// `vertex_count[k]` vertices and a firmware transforms only those. Each level's triangles are in
// vertex-cache order.
struct lod_chain {
    host_mesh vertices;  // every vertex; `indices` empty
    std::vector<std::vector<std::uint16_t>> indices;  // per level
    std::vector<std::uint32_t> vertex_count;          // per level: the prefix of `vertices` it uses
    std::vector<double> error;                        // per level: the simplifier's error (level 0: 0)
};

lod_chain make_lods(const host_mesh& full, int levels);

// Level `k` of a chain as a host_mesh: the vertices it uses, or (`all_vertices`) every vertex of the
// chain, so that the host's framing (bounding sphere of the vertices) matches level 0's.
host_mesh lod_level(const lod_chain& c, std::size_t k, bool all_vertices = false);

} // namespace q3d::sim
