// host_sim/scenes/procedural.cpp - sphere, torus, cube and icosphere (y up, the model's front toward +z).
#include <cmath>
#include <cstdint>
#include <vector>

#include "q3d/meshes/icosphere.hpp"

#include "scenes/scene_builders.hpp"
#include "scenes/surface.hpp"

namespace q3d::sim {

namespace {
constexpr double pi = 3.14159265358979323846;

// Turn about y by `yaw`, then about x by `pitch` (positive tips +y toward the viewer at +z).
void turn(raw_vec3& v, double yaw, double pitch) {
    const raw_vec3 a = {v.x * std::cos(yaw) + v.z * std::sin(yaw), v.y, -v.x * std::sin(yaw) + v.z * std::cos(yaw)};
    v = {a.x, a.y * std::cos(pitch) - a.z * std::sin(pitch), a.y * std::sin(pitch) + a.z * std::cos(pitch)};
}

} // namespace

raw_mesh build_sphere() {
    raw_mesh m;
    // 48 around, 24 from pole to pole: ~2200 triangles; the normals are the exact radial ones.
    add_grid(m, 48, 24, [](double u, double v) {
        const double phi = 2 * pi * u, theta = pi * v;
        const raw_vec3 p = {std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
        return surface_point{p, p};
    }, true);
    return m;
}

raw_mesh build_torus() {
    raw_mesh m;
    // Ring radius 1, tube radius 0.4, lying in the xz plane; 48 x 24 cells, exact normals.
    constexpr double ring = 1.0, tube = 0.4;
    add_grid(m, 48, 24, [](double u, double v) {
        const double a = 2 * pi * u, b = 2 * pi * v;
        const raw_vec3 n = {std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a)};
        const raw_vec3 c = {ring * std::cos(a), 0, -ring * std::sin(a)};
        return surface_point{{c.x + tube * n.x, c.y + tube * n.y, c.z + tube * n.z}, n};
    }, true);
    return m;
}

raw_mesh build_cube() {
    raw_mesh m;
    // Six faces, each its own 4 vertices with the face normal (sharp edges), then stood on a corner
    // toward the viewer (45 degrees about y, 35.26 about x: the isometric view) so three faces show
    // and the turntable shows all six; a face-on cube would show one flat square.
    const raw_vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const raw_vec3& n : normals) {
        // Two axes spanning the face, chosen so that (a x b) = n keeps the winding outward.
        const raw_vec3 a = std::fabs(n.y) > 0 ? raw_vec3{0, 0, n.y} : raw_vec3{-n.z, 0, n.x};
        const raw_vec3 b = {n.y * a.z - n.z * a.y, n.z * a.x - n.x * a.z, n.x * a.y - n.y * a.x};
        add_grid(m, 1, 1, [&](double u, double v) {
            const double s = 2 * u - 1, t = 2 * v - 1;
            return surface_point{{n.x + s * a.x + t * b.x, n.y + s * a.y + t * b.y, n.z + s * a.z + t * b.z}, n};
        }, true);
    }
    const double pitch = std::atan(1 / std::sqrt(2.0));
    for (raw_vec3& p : m.positions) turn(p, pi / 4, pitch);
    for (raw_vec3& n : m.normals) turn(n, pi / 4, pitch);
    return m;
}

raw_mesh build_icosphere(int frequency) {
    // lib's generator (meshes/icosphere.hpp: counter-clockwise from outside, unit normals), in units.
    const std::uint32_t nv = meshes::icosphere_vertex_count(frequency), nt = meshes::icosphere_triangle_count(frequency);
    std::vector<std::int16_t> pos(3 * nv), nrm(3 * nv);
    std::vector<std::uint16_t> idx(3 * nt);
    mesh lm{};
    raw_mesh m;
    if (meshes::make_icosphere(frequency, pos.data(), nrm.data(), idx.data(), nv, nt, lm) != status::ok) return m;
    for (std::uint32_t i = 0; i < nv; ++i) {
        m.positions.push_back({pos[3 * i] / 16384.0, pos[3 * i + 1] / 16384.0, pos[3 * i + 2] / 16384.0});
        m.normals.push_back({nrm[3 * i] / 16384.0, nrm[3 * i + 1] / 16384.0, nrm[3 * i + 2] / 16384.0});
    }
    m.triangles.assign(idx.begin(), idx.end());
    return m;
}

} // namespace q3d::sim
