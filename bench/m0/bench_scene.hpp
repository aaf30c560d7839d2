// bench/m0/bench_scene.hpp - the benchmark's scene: the simulator's standard camera and material
// (host_sim/render/scene_setup.cpp) with one directional light, a viewer at infinity and shininess 32,
// built from lib/'s public API only, as firmware would.
//
// Camera at (0, 0, 3.1) looking at the origin, 40 degrees vertical field of view, near 1/2, far 10;
// the model is the mesh's unit fit (its `scale` undone), not turned; sub_bits 4, back faces culled.
// Light from (-1, 1, 1) in view space, colour (210, 210, 200), white ambient; material ambient
// (28, 24, 22), diffuse (200, 130, 96), specular (170, 170, 170). The specular table has
// recommended_specular_bits(32) = 10 bits (1025 entries, 2050 bytes of RAM).
#pragma once
#include <cstdint>

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/shade/light.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/shade/vertex.hpp"

namespace m0bench {

inline constexpr int frame_width = 240, frame_height = 240, shininess = 32;
inline constexpr int specular_bits = q3d::shade::recommended_specular_bits(shininess);
inline constexpr unsigned scene_features = q3d::shade::feature_specular;  // what this lighting needs

struct bench_scene {
    q3d::mesh mesh;
    q3d::shade::shade_transform st;
    q3d::shade::lighting<1> lt;
    q3d::shade::specular_table spec;
    std::uint16_t spec_storage[q3d::shade::specular_table::entries_for(specular_bits)];
    q3d::draw_config cfg;
};

inline q3d::q16_16 ratio(int num, int den) { return q3d::q16_16::ratio(num, den); }

inline q3d::status set_camera(bench_scene& s) {
    q3d::mat4 view{}, proj{};
    const q3d::vec3_16 eye{ratio(0, 1), ratio(0, 1), ratio(31, 10)}, target{ratio(0, 1), ratio(0, 1), ratio(0, 1)},
        up{ratio(0, 1), ratio(1, 1), ratio(0, 1)};
    q3d::status st = q3d::look_at(eye, target, up, view);
    if (st == q3d::status::ok)
        st = q3d::perspective(q3d::degrees(40), ratio(frame_width, frame_height), ratio(1, 2), ratio(10, 1), proj);
    const std::int32_t scale = s.mesh.scale.raw();
    const q3d::q16_16 unfit = scale > 0 ? q3d::q16_16::ratio(65536, scale) : q3d::q16_16::one();
    const q3d::mat4 model = q3d::rotation_y(0) * q3d::scale_matrix(unfit);
    s.st = q3d::shade::rigid_shade_transform(q3d::make_transform(s.mesh, model, view, proj), 12);
    s.cfg.width = frame_width;
    s.cfg.height = frame_height;
    s.cfg.raster.sub_bits = 4;
    s.cfg.raster.clip = q3d::rect{0, 0, frame_width, frame_height};
    s.cfg.raster.cull = q3d::cull_mode::back;
    return st;
}

inline q3d::status set_lighting(bench_scene& s) {
    q3d::shade::light_set<1> lights{};
    q3d::shade::light dir{};
    dir.kind = q3d::shade::light_kind::directional;
    dir.vector = {ratio(-1, 1), ratio(1, 1), ratio(1, 1)};
    dir.color = {210, 210, 200};
    lights.add(dir);
    lights.ambient = {255, 255, 255};
    lights.viewer = q3d::shade::viewer_kind::infinite;
    q3d::shade::material mat{};
    mat.ambient = {28, 24, 22};
    mat.diffuse = {200, 130, 96};
    mat.specular = {170, 170, 170};
    mat.shininess = shininess;
    q3d::status st = q3d::shade::prepare(lights, mat, s.st.position_frac_bits, s.lt);
    if (st == q3d::status::ok)
        st = q3d::shade::prepare_specular(s.spec, s.spec_storage, sizeof s.spec_storage / sizeof s.spec_storage[0],
                                          specular_bits, shininess);
    if (st == q3d::status::ok && s.lt.features != scene_features) st = q3d::status::bad_argument;
    return st;
}

// Every field is set here: the bare-metal start-up runs no constructors of globals.
inline q3d::status make_scene(const q3d::mesh& m, bench_scene& s) {
    s.mesh = m;
    s.cfg = q3d::draw_config{};
    const q3d::status st = set_camera(s);
    return st == q3d::status::ok ? set_lighting(s) : st;
}

} // namespace m0bench
