// A scene as firmware would build it: a UV sphere made with q3d's own integer sin/cos and normals,
// static storage only (no heap), one directional and one point light, in a q3d::scene with the
// program's own camera, drawn in bands through the front door (q3d::draw_bands). Used by the
// firmware-style programs (firmware_scene, firmware_gouraud, firmware_api).
#pragma once
#include <cstdint>

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/normals.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/math/trig.hpp"
#include "q3d/scene.hpp"

namespace fw {

inline constexpr int sphere_segments = 16, sphere_rings = 10;
inline constexpr int sphere_vertices = sphere_segments * (sphere_rings - 1) + 2;
inline constexpr int sphere_triangles = 2 * sphere_segments * (sphere_rings - 1);

struct sphere_storage {
    std::int16_t positions[3 * sphere_vertices];
    std::int16_t normals[3 * sphere_vertices];
    std::uint16_t indices[3 * sphere_triangles];
};

// Ring r of a UV sphere (1 .. rings-1 between the poles), segment s; vertex 0 is the top pole and the
// last one the bottom pole. Triangles wind counter-clockwise seen from outside.
inline std::uint16_t ring_vertex(int r, int s) {
    return static_cast<std::uint16_t>(1 + (r - 1) * sphere_segments + (s % sphere_segments));
}

inline void put_triangle(sphere_storage& m, int& t, std::uint16_t a, std::uint16_t b, std::uint16_t c) {
    m.indices[3 * t] = a;
    m.indices[3 * t + 1] = b;
    m.indices[3 * t + 2] = c;
    ++t;
}

inline void sphere_positions(sphere_storage& m) {
    auto put = [&m](int v, std::int32_t x, std::int32_t y, std::int32_t z) {
        m.positions[3 * v] = static_cast<std::int16_t>(x);
        m.positions[3 * v + 1] = static_cast<std::int16_t>(y);
        m.positions[3 * v + 2] = static_cast<std::int16_t>(z);
    };
    put(0, 0, 16384, 0);
    put(sphere_vertices - 1, 0, -16384, 0);
    for (int r = 1; r < sphere_rings; ++r) {
        const auto theta = static_cast<std::uint16_t>(r * 32768 / sphere_rings);
        const std::int32_t st = q3d::sin_q2_14(theta).raw(), ct = q3d::cos_q2_14(theta).raw();
        for (int s = 0; s < sphere_segments; ++s) {
            const auto phi = static_cast<std::uint16_t>(s * 65536 / sphere_segments);
            const std::int32_t sp = q3d::sin_q2_14(phi).raw(), cp = q3d::cos_q2_14(phi).raw();
            put(ring_vertex(r, s), (st * cp) >> 14, ct, -((st * sp) >> 14));
        }
    }
}

inline void sphere_indices(sphere_storage& m) {
    int t = 0;
    const auto bottom = static_cast<std::uint16_t>(sphere_vertices - 1);
    for (int s = 0; s < sphere_segments; ++s) {
        put_triangle(m, t, 0, ring_vertex(1, s), ring_vertex(1, s + 1));
        for (int r = 1; r + 1 < sphere_rings; ++r) {
            put_triangle(m, t, ring_vertex(r, s), ring_vertex(r + 1, s), ring_vertex(r + 1, s + 1));
            put_triangle(m, t, ring_vertex(r, s), ring_vertex(r + 1, s + 1), ring_vertex(r, s + 1));
        }
        put_triangle(m, t, ring_vertex(sphere_rings - 1, s), bottom, ring_vertex(sphere_rings - 1, s + 1));
    }
}

inline q3d::status build_sphere(sphere_storage& m, q3d::mesh& out) {
    sphere_positions(m);
    sphere_indices(m);
    out = q3d::mesh{};
    out.positions = m.positions;
    out.indices = m.indices;
    out.vertex_count = sphere_vertices;
    out.triangle_count = sphere_triangles;
    const q3d::status s = q3d::compute_vertex_normals(out, m.normals);
    out.normals = m.normals;
    return s;
}

inline constexpr int scene_max_lights = 2;
inline constexpr int specular_bits = 9;  // 513 entries, 1 KiB: fits a Cortex-M0's RAM

// The front door's scene (q3d/scene.hpp); SpecularBits 0 for a program without specular light (no
// t^n table, no pow linked).
template <int SpecularBits = specular_bits>
using scene = q3d::scene<scene_max_lights, SpecularBits>;

inline q3d::q16_16 qr(int num, int den) { return q3d::q16_16::ratio(num, den); }

// The camera, the program's own: at (0, 1/2, 3) looking at the origin, 45 degrees, the model turned.
inline q3d::status scene_camera(const q3d::mesh& m, int width, int height, std::uint16_t turn,
                                q3d::draw_transform& out) {
    q3d::mat4 view{}, proj{};
    const q3d::vec3_16 eye{qr(0, 1), qr(1, 2), qr(3, 1)}, target{qr(0, 1), qr(0, 1), qr(0, 1)},
        up{qr(0, 1), qr(1, 1), qr(0, 1)};
    q3d::status s = q3d::look_at(eye, target, up, view);
    if (s == q3d::status::ok) s = q3d::perspective(q3d::degrees(45), qr(width, height), qr(1, 2), qr(10, 1), proj);
    out = q3d::make_transform(m, q3d::rotation_y(turn), view, proj);
    return s;
}

// shininess 0: no specular term at all (no pow table is built, so Gouraud-only firmware links no pow).
template <int B>
void scene_lights(scene<B>& sc, int shininess, bool point_light) {
    sc.lights = q3d::shade::light_set<scene_max_lights>{};
    q3d::shade::light dir{};
    dir.vector = {qr(-1, 1), qr(1, 1), qr(1, 1)};
    dir.color = {220, 220, 210};
    sc.lights.add(dir);
    if (point_light) {
        q3d::shade::light pt{};
        pt.kind = q3d::shade::light_kind::point;
        pt.vector = {qr(3, 2), qr(1, 1), qr(-3, 2)};
        pt.color = {160, 140, 110};
        sc.lights.add(pt);
    }
    sc.material = q3d::shade::material{};
    sc.material.diffuse = {200, 120, 90};
    sc.material.shininess = shininess > 0 ? shininess : 1;
    if (shininess == 0) sc.material.specular = {0, 0, 0};
}

// Every field the draw reads is set here (the bare-metal start-up runs no constructors of globals).
template <int B>
q3d::status make_scene(scene<B>& sc, const q3d::mesh& m, int width, int height, std::uint16_t turn, int shininess,
                       bool point_light) {
    sc.model = m;
    sc.sub_bits = 4;
    sc.cull = q3d::cull_mode::back;
    sc.background = {0, 0, 0};
    sc.spec_shininess = 0;
    scene_lights(sc, shininess, point_light);
    q3d::draw_transform xf{};
    const q3d::status s = scene_camera(m, width, height, turn, xf);
    return s == q3d::status::ok ? q3d::prepare(sc, width, height, xf) : s;
}

} // namespace fw
