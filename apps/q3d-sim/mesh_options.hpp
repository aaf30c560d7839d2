// apps/q3d-sim/mesh_options.hpp - the options that say how a mesh file is read and reduced, shared by
// render, animate (--mesh) and meshc: --meshes, --loader, --crease, --max-triangles, --max-error.
#pragma once
#include <cstdint>
#include <string>

#include "args.hpp"
#include "mesh_io/load_options.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

struct mesh_file_request {
    std::string meshes = "all";
    std::string loader = "auto";
    double crease = 0;
    std::uint32_t max_triangles = 0;
    double max_error = 0;  // percent of the model's size, as typed
    bool keep_order = false;  // meshc --keep-order: the file's triangle and vertex order, not the cache's
};

void add_mesh_file_options(arg_parser& p, mesh_file_request& r);

mesh_load_options to_load_options(const mesh_file_request& r);

// When --max-triangles or --max-error asks, simplify `mesh` and (unless `quiet`: then no render either)
// print one line naming `what`: triangles, vertices, the simplifier's error and the PSNR of a 240x240
// render against the full mesh's (render/reduction.hpp). False + err.
bool reduce_mesh(const std::string& what, const mesh_file_request& r, bool quiet, host_mesh& mesh, std::string& err);

// Load `file` (warnings printed), reduce_mesh, then order_for_vertex_cache (mesh_opt.hpp) unless
// keep_order: the mesh meshc writes. False + err.
bool load_mesh_file(const std::string& file, const mesh_file_request& r, bool quiet, host_mesh& mesh,
                    std::string& err);

} // namespace q3d::sim
