// host_sim/scenes/surface.cpp - parametric grids into oriented triangles.
#include "scenes/surface.hpp"

#include <cmath>
#include <vector>

namespace q3d::sim {

namespace {

raw_vec3 sub(raw_vec3 a, raw_vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
raw_vec3 cross(raw_vec3 a, raw_vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(raw_vec3 a, raw_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

} // namespace

void add_grid(raw_mesh& mesh, int nu, int nv, const std::function<surface_point(double u, double v)>& f,
              bool with_normals) {
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
    const std::uint32_t nbase = static_cast<std::uint32_t>(mesh.normals.size());
    std::vector<raw_vec3> outward;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            const surface_point p = f(double(i) / nu, double(j) / nv);
            mesh.positions.push_back(p.position);
            outward.push_back(p.outward);
            if (with_normals) {
                const double len = std::sqrt(dot(p.outward, p.outward));
                mesh.normals.push_back(len > 0 ? raw_vec3{p.outward.x / len, p.outward.y / len, p.outward.z / len}
                                               : raw_vec3{0, 0, 1});
            }
        }
    const auto at = [&](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
    const auto add_triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const raw_vec3& pa = mesh.positions[base + a];
        const raw_vec3 n = cross(sub(mesh.positions[base + b], pa), sub(mesh.positions[base + c], pa));
        const raw_vec3 o = {outward[a].x + outward[b].x + outward[c].x, outward[a].y + outward[b].y + outward[c].y,
                            outward[a].z + outward[b].z + outward[c].z};
        if (dot(n, o) < 0) std::swap(b, c);
        for (std::uint32_t k : {a, b, c}) {
            mesh.triangles.push_back(base + k);
            if (with_normals) mesh.corner_normals.push_back(static_cast<std::int32_t>(nbase + k));
        }
    };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            add_triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add_triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
}

} // namespace q3d::sim
