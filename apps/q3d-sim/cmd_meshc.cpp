// apps/q3d-sim/cmd_meshc.cpp - q3d-sim meshc: a mesh file or built-in scene to a C++ header of const
// arrays in q3d::mesh form, for firmware.
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "mesh_options.hpp"
#include "mesh_io/load.hpp"
#include "mesh_io/mesh_opt.hpp"
#include "mesh_io/meshc.hpp"
#include "render/reduction.hpp"
#include "scenes/scenes.hpp"

namespace q3d::sim {

namespace {

bool write_text_file(const std::string& path, const std::string& text, std::string& err) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) {
        err = "cannot write " + path;
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) err = "cannot write " + path + " (disk full?)";
    return ok && closed;
}

// More levels than this reduce a 65536-vertex mesh to a handful of triangles.
constexpr int max_lod_levels = 8;

// Per level: triangles, vertices, the simplifier's error and the PSNR against the full mesh at the size
// pick_lod draws it (level k at 1/2^k of the frame).
bool report_lods(const lod_chain& chain, std::string& err) {
    const host_mesh full = lod_level(chain, 0);  // numbered as the chain, like the levels
    const render_options view = reduction_view(full);
    for (std::size_t k = 0; k < chain.indices.size(); ++k) {
        const host_mesh level = lod_level(chain, k, true);
        double psnr = 0;
        const double share = 1.0 / double(1u << k);
        if (!reduction_psnr(full, level.indices, view, share, psnr, err)) return false;
        std::printf("level %zu: %zu triangles, %u vertices, error %.3g %% of the size, PSNR %.2f dB against the full "
                    "mesh at %.4g of the 240x240 frame\n",
                    k, chain.indices[k].size() / 3, chain.vertex_count[k], chain.error[k] * 100, psnr, share);
    }
    return true;
}

// A built-in scene, reduced as asked, in vertex-cache order unless --keep-order (as load_mesh_file).
bool load_scene_for_meshc(const std::string& scene, std::uint32_t seed, const mesh_file_request& req, bool quiet,
                          host_mesh& mesh, std::string& err) {
    if (!make_scene_mesh(scene, seed, mesh, err) || !reduce_mesh("scene " + scene, req, quiet, mesh, err)) return false;
    if (!req.keep_order) order_for_vertex_cache(mesh);
    return true;
}

} // namespace

int cmd_meshc(int argc, char** argv) {
    arg_parser p("meshc", "Convert a mesh file (glTF, FBX, COLLADA, PLY, 3DS, OFF, OBJ, STL, ...) or a built-in "
                          "scene into a C++ header of const arrays (q2_14 positions and normals, uint16 indices) "
                          "ready for flash, triangles in vertex-cache order.");
    std::string file, scene, name, out;
    std::uint32_t seed = 1;
    int lods = 1;
    mesh_file_request req;
    p.positional("FILE", "the mesh file (or use --scene)", &file, false);
    p.choice_option("--scene", scene_names(), "a built-in scene instead of a file", &scene);
    p.uint_option("--seed", "N", "random seed (the fan scene)", &seed);
    p.string_option("--name", "NAME", "C++ identifier of the mesh (arrays are NAME_positions, ...)", &name);
    p.string_option("--output", "FILE.hpp", "the header to write", &out, 'o');
    add_mesh_file_options(p, req);
    p.flag("--keep-order", "keep the source's triangle and vertex order (to measure what the cache order changes)",
           &req.keep_order);
    p.int_option("--lods", "N", "write N levels of detail, each a quarter of the previous one's triangles", &lods, 1,
                 max_lod_levels);
    p.epilog("examples:\n  q3d-sim meshc model.obj --name model -o model.hpp\n"
             "  q3d-sim meshc --scene teapot --name teapot -o teapot.hpp\n"
             "  q3d-sim meshc scan.glb --max-triangles 2000 --lods 3 --name scan -o scan.hpp\n");
    if (auto stop = p.parse(argc, argv)) return *stop;
    if (file.empty() == scene.empty()) return p.usage_error("give exactly one of FILE and --scene");
    if (name.empty()) return p.usage_error("--name is required");
    if (!is_valid_mesh_name(name)) return p.usage_error("--name: '" + name + "' is not a usable C++ identifier");
    if (out.empty()) return p.usage_error("-o/--output is required");

    for (const char* o : {"--meshes", "--loader", "--crease"})
        if (p.given(o) && file.empty()) return p.usage_error(std::string(o) + " reads a mesh file; give FILE");

    host_mesh mesh;
    std::string err;
    if (!(file.empty() ? load_scene_for_meshc(scene, seed, req, p.quiet(), mesh, err)
                       : load_mesh_file(file, req, p.quiet(), mesh, err)))  // both in vertex-cache order
        return fail(err);
    if (!mesh.scale_note.empty()) warn(mesh.scale_note);
    const std::string source = file.empty() ? "scene " + scene : file;
    std::size_t bytes = 0;
    std::string text;
    if (lods > 1 && req.keep_order) return p.usage_error("--lods orders each level for the cache; drop --keep-order");
    if (lods > 1) {
        const lod_chain chain = make_lods(mesh, lods);
        if (!p.quiet() && !report_lods(chain, err)) return fail(err);
        text = mesh_lods_header(chain, name, source, bytes);
    } else {
        text = mesh_header(mesh, name, source, bytes);
    }
    if (!write_text_file(out, text, err)) return fail(err);
    if (!p.quiet())
        std::printf("%s: %s, %zu vertices, %zu triangles, %zu bytes of flash\n", out.c_str(), name.c_str(),
                    mesh.positions.size() / 3, mesh.indices.size() / 3, bytes);
    return 0;
}

} // namespace q3d::sim
