// bench/m0/bench_scene.hpp - the benchmark's scene: a q3d::scene (q3d/scene.hpp, the front door) with
// the simulator's standard camera and material (host_sim/render/scene_setup.cpp), one directional
// light, a viewer at infinity and shininess 32, built from lib/'s public API only, as firmware would.
//
// Camera (prepare with the caller's camera): at (0, 0, 3.1) looking at the origin, 40 degrees vertical
// field of view, near 1/2, far 10; the model is the mesh's unit fit (its `scale` undone), not turned;
// sub_bits 4, back faces culled. Light from (-1, 1, 1) in view space, colour (210, 210, 200), white
// ambient; material ambient (28, 24, 22), diffuse (200, 130, 96), specular (170, 170, 170). The
// specular table has recommended_specular_bits(32) = 10 bits (1025 entries, 2050 bytes of RAM).
#pragma once
#include <cstdint>

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/scene.hpp"

namespace m0bench {

inline constexpr int frame_width = 240, frame_height = 240, shininess = 32;
inline constexpr int specular_bits = q3d::shade::recommended_specular_bits(shininess);
inline constexpr unsigned scene_features = q3d::shade::feature_specular;  // what this lighting needs

using bench_scene = q3d::scene<1, specular_bits>;

inline q3d::q16_16 ratio(int num, int den) { return q3d::q16_16::ratio(num, den); }

inline q3d::status camera_transform(const q3d::mesh& m, q3d::draw_transform& out) {
    q3d::mat4 view{}, proj{};
    const q3d::vec3_16 eye{ratio(0, 1), ratio(0, 1), ratio(31, 10)}, target{ratio(0, 1), ratio(0, 1), ratio(0, 1)},
        up{ratio(0, 1), ratio(1, 1), ratio(0, 1)};
    q3d::status st = q3d::look_at(eye, target, up, view);
    if (st == q3d::status::ok)
        st = q3d::perspective(q3d::degrees(40), ratio(frame_width, frame_height), ratio(1, 2), ratio(10, 1), proj);
    const std::int32_t scale = m.scale.raw();
    const q3d::q16_16 unfit = scale > 0 ? q3d::q16_16::ratio(65536, scale) : q3d::q16_16::one();
    out = q3d::make_transform(m, q3d::rotation_y(0) * q3d::scale_matrix(unfit), view, proj);
    return st;
}

inline void set_lighting(bench_scene& s) {
    s.lights = q3d::shade::light_set<1>{};
    q3d::shade::light dir{};
    dir.kind = q3d::shade::light_kind::directional;
    dir.vector = {ratio(-1, 1), ratio(1, 1), ratio(1, 1)};
    dir.color = {210, 210, 200};
    s.lights.add(dir);
    s.lights.ambient = {255, 255, 255};
    s.lights.viewer = q3d::shade::viewer_kind::infinite;
    s.material = q3d::shade::material{};
    s.material.ambient = {28, 24, 22};
    s.material.diffuse = {200, 130, 96};
    s.material.specular = {170, 170, 170};
    s.material.shininess = shininess;
}

// Every field the draw reads is set here: the bare-metal start-up runs no constructors of globals.
inline q3d::status make_scene(const q3d::mesh& m, bench_scene& s) {
    s.model = m;
    s.sub_bits = 4;
    s.cull = q3d::cull_mode::back;
    s.spec_shininess = 0;
    set_lighting(s);
    q3d::draw_transform xf{};
    q3d::status st = camera_transform(m, xf);
    if (st == q3d::status::ok) st = q3d::prepare(s, frame_width, frame_height, xf);
    if (st == q3d::status::ok && s.lt.features != scene_features) st = q3d::status::bad_argument;
    return st;
}

} // namespace m0bench
