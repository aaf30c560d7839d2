// A scene as firmware would build it: a UV sphere made with q3d's own integer sin/cos and normals,
// static storage only (no heap), one directional and one point light, rendered in bands into an RGB565
// band buffer. Used by the firmware-style programs (firmware_scene, firmware_gouraud, firmware_api).
#pragma once
#include <cstdint>

#include "q3d/band.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/normals.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/math/trig.hpp"
#include "q3d/shade/light.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/shade/vertex.hpp"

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

struct scene {
    q3d::mesh mesh;
    q3d::shade::shade_transform st;
    q3d::shade::lighting<scene_max_lights> lt;
    q3d::shade::specular_table spec;
    std::uint16_t spec_storage[(1 << specular_bits) + 1];
    q3d::draw_config cfg;
};

inline q3d::q16_16 qr(int num, int den) { return q3d::q16_16::ratio(num, den); }

inline q3d::status scene_camera(scene& sc, int width, int height, std::uint16_t turn) {
    q3d::mat4 view{}, proj{};
    const q3d::vec3_16 eye{qr(0, 1), qr(1, 2), qr(3, 1)}, target{qr(0, 1), qr(0, 1), qr(0, 1)},
        up{qr(0, 1), qr(1, 1), qr(0, 1)};
    q3d::status s = q3d::look_at(eye, target, up, view);
    if (s == q3d::status::ok) s = q3d::perspective(q3d::degrees(45), qr(width, height), qr(1, 2), qr(10, 1), proj);
    sc.st = q3d::shade::rigid_shade_transform(q3d::make_transform(sc.mesh, q3d::rotation_y(turn), view, proj), 12);
    sc.cfg.width = width;
    sc.cfg.height = height;
    sc.cfg.raster.sub_bits = 4;
    sc.cfg.raster.cull = q3d::cull_mode::back;
    return s;
}

// shininess 0: no specular term at all (no pow table is built, so Gouraud-only firmware links no pow).
inline q3d::status scene_lights(scene& sc, int shininess, bool point_light) {
    q3d::shade::light_set<scene_max_lights> lights{};
    q3d::shade::light dir{};
    dir.vector = {qr(-1, 1), qr(1, 1), qr(1, 1)};
    dir.color = {220, 220, 210};
    lights.add(dir);
    if (point_light) {
        q3d::shade::light pt{};
        pt.kind = q3d::shade::light_kind::point;
        pt.vector = {qr(3, 2), qr(1, 1), qr(-3, 2)};
        pt.color = {160, 140, 110};
        lights.add(pt);
    }
    q3d::shade::material mat{};
    mat.diffuse = {200, 120, 90};
    mat.shininess = shininess > 0 ? shininess : 1;
    if (shininess == 0) mat.specular = {0, 0, 0};
    q3d::status s = q3d::shade::prepare(lights, mat, sc.st.position_frac_bits, sc.lt);
    if (s == q3d::status::ok && shininess > 0)
        s = q3d::shade::prepare_specular(sc.spec, sc.spec_storage, sizeof sc.spec_storage / sizeof sc.spec_storage[0],
                                         specular_bits, shininess);
    return s;
}

inline q3d::status make_scene(scene& sc, const q3d::mesh& m, int width, int height, std::uint16_t turn,
                              int shininess, bool point_light) {
    sc.mesh = m;
    const q3d::status s = scene_camera(sc, width, height, turn);
    return s == q3d::status::ok ? scene_lights(sc, shininess, point_light) : s;
}

// Render the scene in bands of `band_lines` rows; draw(band_config, band, depth) draws one band.
template <class DrawFn, class DoneFn>
q3d::status render_in_bands(scene& sc, q3d::rgb565* color, std::uint16_t* depth, int band_lines, DrawFn&& draw,
                            DoneFn&& done) {
    return q3d::render_bands<q3d::rgb565>(
        sc.cfg.width, sc.cfg.height, band_lines, color, depth,
        [&](q3d::framebuffer<q3d::rgb565>& band, q3d::depth_buffer* z) {
            q3d::clear(band, q3d::rgb565::from_rgb8(0, 0, 0));
            q3d::draw_config cfg = sc.cfg;
            cfg.raster.clip = band.bounds();
            return draw(cfg, band, z);
        },
        done);
}

} // namespace fw
