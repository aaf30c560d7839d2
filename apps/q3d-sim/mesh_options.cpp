// apps/q3d-sim/mesh_options.cpp - see mesh_options.hpp.
#include "mesh_options.hpp"

#include <cstdio>
#include <vector>

#include "mesh_io/load.hpp"
#include "mesh_io/mesh_opt.hpp"
#include "render/reduction.hpp"

namespace q3d::sim {

void add_mesh_file_options(arg_parser& p, mesh_file_request& r) {
    p.choice_option("--meshes", {"all", "first"},
                    "a scene file's meshes: all, each moved by its node's transform, or the first only", &r.meshes);
    p.choice_option("--loader", {"auto", "assimp"},
                    "auto: OBJ and STL by the built-in parsers (line-numbered errors), the rest by assimp; "
                    "assimp: every format by assimp", &r.loader);
    p.double_option("--crease", "DEG",
                    "computed normals stay sharp across edges steeper than this (0: smooth everywhere)", &r.crease,
                    0, 179);
    p.uint_option("--max-triangles", "N", "simplify to at most N triangles (meshoptimizer; 0: no limit)",
                  &r.max_triangles);
    p.double_option("--max-error", "PCT",
                    "simplify while the surface moves at most PCT % of the model's size (0: no bound)", &r.max_error,
                    0, 100);
}

mesh_load_options to_load_options(const mesh_file_request& r) {
    mesh_load_options o;
    o.meshes = r.meshes == "first" ? mesh_selection::first : mesh_selection::all;
    o.loader = r.loader == "assimp" ? mesh_loader::assimp : mesh_loader::automatic;
    o.crease_degrees = r.crease;
    o.max_triangles = r.max_triangles;
    o.max_error = r.max_error / 100;
    return o;
}

bool reduce_mesh(const std::string& what, const mesh_file_request& r, bool quiet, host_mesh& mesh, std::string& err) {
    const mesh_load_options o = to_load_options(r);
    if (o.max_triangles == 0 && !(o.max_error > 0)) return true;
    double error = 0, psnr = 0;
    host_mesh reduced = mesh;
    reduced.indices = simplified_indices(mesh, o.max_triangles, o.max_error, error);
    if (!quiet && !reduction_psnr(mesh, reduced.indices, reduction_view(mesh), 1.0, psnr, err)) return false;
    drop_unused_vertices(reduced);
    if (!quiet)
        std::printf("%s: simplified to %zu triangles, %zu vertices (from %zu, %zu); error %.3g %% of the size; "
                    "PSNR %.2f dB against the full mesh (240x240 gouraud)\n",
                    what.c_str(), reduced.indices.size() / 3, reduced.positions.size() / 3, mesh.indices.size() / 3,
                    mesh.positions.size() / 3, error * 100, psnr);
    mesh = std::move(reduced);
    return true;
}

bool load_mesh_file(const std::string& file, const mesh_file_request& r, bool quiet, host_mesh& mesh,
                    std::string& err) {
    std::vector<std::string> warnings;
    const bool ok = load_mesh(file, to_load_options(r), mesh, warnings, err);
    for (const std::string& w : warnings) warn(w);
    if (!ok || !reduce_mesh(file, r, quiet, mesh, err)) return false;
    if (!r.keep_order) order_for_vertex_cache(mesh);  // what meshc writes: render --mesh draws the header's order
    return true;
}

} // namespace q3d::sim
