// host_sim/scenes/scenes.cpp - the built-in scenes by name.
#include "scenes/scenes.hpp"

#include <string_view>

#include "mesh_io/fit.hpp"
#include "mesh_io/load.hpp"
#include "scenes/assets.hpp"
#include "scenes/scene_builders.hpp"

namespace q3d::sim {

namespace {

// Patch subdivision of the teapot: 8 x 8 quads per patch, 32 patches -> about 4000 triangles.
constexpr int teapot_segments = 8;
// The icosphere scene: 80 faces, large triangles (where the segment method pays most).
constexpr int icosphere_frequency = 2;

bool fitted(const raw_mesh& raw, const std::string& name, host_mesh& out, std::string& err) {
    std::vector<std::string> warnings;  // the built-in geometry loses nothing worth a warning
    return fit_mesh(raw, name, out, warnings, err);
}

} // namespace

const std::vector<std::string>& scene_names() {
    static const std::vector<std::string> names = {"teapot", "sphere", "torus", "cube", "bunny", "fan", "icosphere"};
    return names;
}

bool make_scene_mesh(const std::string& name, std::uint32_t seed, host_mesh& out, std::string& err) {
    if (name == "sphere") return fitted(build_sphere(), name, out, err);
    if (name == "torus") return fitted(build_torus(), name, out, err);
    if (name == "cube") return fitted(build_cube(), name, out, err);
    if (name == "icosphere") return fitted(build_icosphere(icosphere_frequency), name, out, err);
    if (name == "teapot") return fitted(build_teapot(teapot_segments), name, out, err);
    if (name == "fan") {
        out = build_fan(seed);
        return true;
    }
    if (name == "bunny") {
        std::vector<std::string> warnings;
        const std::string_view text(reinterpret_cast<const char*>(assets::bunny_obj), assets::bunny_obj_size);
        return load_mesh_data(text, mesh_format::obj, "bunny.obj (built in)", out, warnings, err);
    }
    err = "unknown scene '" + name + "'";
    return false;
}

} // namespace q3d::sim
