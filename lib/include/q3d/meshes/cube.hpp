// q3d/meshes/cube.hpp - a built-in cube, so a first program needs no mesh file.
//
//   q3d::mesh m = q3d::meshes::cube();   // const arrays in flash, nothing to fill
//
// The cube [-1, 1]^3 (positions raw +-16384 in q2_14, scale 1): 24 vertices (4 per face, so each face
// has its own flat normal), 12 triangles, counter-clockwise seen from outside (q3d.hpp's convention;
// tests/scene/test_meshes.cpp checks the winding and the normals). 288 bytes of data.
#pragma once
#include <cstdint>

#include "q3d/mesh.hpp"

namespace q3d::meshes {

inline constexpr int cube_vertices = 24, cube_triangles = 12;

struct cube_arrays {
    std::int16_t positions[3 * cube_vertices];
    std::int16_t normals[3 * cube_vertices];
    std::uint16_t indices[3 * cube_triangles];
};

namespace detail {
// Face f: axis a = f / 2, sign s = +1 for even f. Its tangents u = s * e(a+1), v = e(a+2) satisfy
// u x v = s * e(a) = the outward normal, so corners -u-v, u-v, u+v, -u+v run counter-clockwise.
constexpr cube_arrays build_cube() {
    cube_arrays c{};
    constexpr std::int16_t one = 16384;
    const int du[4] = {-1, 1, 1, -1}, dv[4] = {-1, -1, 1, 1};
    for (int f = 0; f < 6; ++f) {
        const int a = f / 2, s = (f % 2 == 0) ? 1 : -1;
        for (int k = 0; k < 4; ++k) {
            const int v = 4 * f + k;
            int p[3] = {0, 0, 0};
            p[a] = s;
            p[(a + 1) % 3] = s * du[k];
            p[(a + 2) % 3] = dv[k];
            for (int i = 0; i < 3; ++i) {
                c.positions[3 * v + i] = static_cast<std::int16_t>(p[i] * one);
                c.normals[3 * v + i] = static_cast<std::int16_t>(i == a ? s * one : 0);
            }
        }
        const int tri[6] = {0, 1, 2, 0, 2, 3};
        for (int k = 0; k < 6; ++k) c.indices[6 * f + k] = static_cast<std::uint16_t>(4 * f + tri[k]);
    }
    return c;
}
} // namespace detail

inline constexpr cube_arrays cube_data = detail::build_cube();

[[nodiscard]] constexpr mesh cube() {
    mesh m{};
    m.positions = cube_data.positions;
    m.normals = cube_data.normals;
    m.indices = cube_data.indices;
    m.vertex_count = cube_vertices;
    m.triangle_count = cube_triangles;
    return m;
}

} // namespace q3d::meshes
