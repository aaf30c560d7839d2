// apps/q3d-sim/cmd_meshc.cpp - q3d-sim meshc: a mesh file or built-in scene to a C++ header of const
// arrays in q3d::mesh form, for firmware.
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "mesh_io/load.hpp"
#include "mesh_io/meshc.hpp"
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

} // namespace

int cmd_meshc(int argc, char** argv) {
    arg_parser p("meshc", "Convert an OBJ/STL file or a built-in scene into a C++ header of const arrays "
                          "(q2_14 positions and normals, uint16 indices) ready for flash.");
    std::string file, scene, name, out;
    std::uint32_t seed = 1;
    p.positional("FILE", "the OBJ or STL file (or use --scene)", &file, false);
    p.choice_option("--scene", scene_names(), "a built-in scene instead of a file", &scene);
    p.uint_option("--seed", "N", "random seed (the fan scene)", &seed);
    p.string_option("--name", "NAME", "C++ identifier of the mesh (arrays are NAME_positions, ...)", &name);
    p.string_option("--output", "FILE.hpp", "the header to write", &out, 'o');
    p.epilog("examples:\n  q3d-sim meshc model.obj --name model -o model.hpp\n"
             "  q3d-sim meshc --scene teapot --name teapot -o teapot.hpp\n");
    if (auto stop = p.parse(argc, argv)) return *stop;
    if (file.empty() == scene.empty()) return p.usage_error("give exactly one of FILE and --scene");
    if (name.empty()) return p.usage_error("--name is required");
    if (!is_valid_mesh_name(name)) return p.usage_error("--name: '" + name + "' is not a usable C++ identifier");
    if (out.empty()) return p.usage_error("-o/--output is required");

    host_mesh mesh;
    std::string err;
    std::vector<std::string> warnings;
    const bool loaded = file.empty() ? make_scene_mesh(scene, seed, mesh, err) : load_mesh(file, mesh, warnings, err);
    for (const std::string& w : warnings) warn(w);
    if (!loaded) return fail(err);
    if (!mesh.scale_note.empty()) warn(mesh.scale_note);
    std::size_t bytes = 0;
    const std::string text = mesh_header(mesh, name, file.empty() ? "scene " + scene : file, bytes);
    if (!write_text_file(out, text, err)) return fail(err);
    if (!p.quiet())
        std::printf("%s: %s, %zu vertices, %zu triangles, %zu bytes of flash\n", out.c_str(), name.c_str(),
                    mesh.positions.size() / 3, mesh.indices.size() / 3, bytes);
    return 0;
}

} // namespace q3d::sim
