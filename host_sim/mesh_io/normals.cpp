// host_sim/mesh_io/normals.cpp - area-weighted vertex normals from the fitted integer positions.
#include "mesh_io/normals.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "q3d/geometry/normals.hpp"

namespace q3d::sim {

namespace {

std::int16_t to_q2_14(double v) {
    const double r = std::round(v * 16384.0);
    return static_cast<std::int16_t>(r > 16384 ? 16384 : (r < -16384 ? -16384 : r));
}

// Exact integer sums normalised in double: for meshes lib/'s function refuses (too many triangles).
void compute_normals_double(host_mesh& mesh) {
    const std::size_t vcount = mesh.positions.size() / 3;
    // Exact sums: each cross product of q2_14 edges is below 2^32, so 2^31 of them fit in int64.
    std::vector<std::int64_t> sum(vcount * 3, 0);
    const auto& p = mesh.positions;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::size_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const std::int64_t e1[3] = {p[b * 3] - p[a * 3], p[b * 3 + 1] - p[a * 3 + 1], p[b * 3 + 2] - p[a * 3 + 2]};
        const std::int64_t e2[3] = {p[c * 3] - p[a * 3], p[c * 3 + 1] - p[a * 3 + 1], p[c * 3 + 2] - p[a * 3 + 2]};
        const std::int64_t n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                   e1[0] * e2[1] - e1[1] * e2[0]};
        for (std::size_t v : {a, b, c})
            for (int k = 0; k < 3; ++k) sum[v * 3 + std::size_t(k)] += n[k];
    }
    mesh.normals.assign(vcount * 3, 0);
    for (std::size_t v = 0; v < vcount; ++v) {
        const double x = double(sum[v * 3]), y = double(sum[v * 3 + 1]), z = double(sum[v * 3 + 2]);
        const double len = std::sqrt(x * x + y * y + z * z);
        if (len == 0) {
            mesh.normals[v * 3 + 2] = 16384;
            continue;
        }
        mesh.normals[v * 3] = to_q2_14(x / len);
        mesh.normals[v * 3 + 1] = to_q2_14(y / len);
        mesh.normals[v * 3 + 2] = to_q2_14(z / len);
    }
}

} // namespace

void compute_normals(host_mesh& mesh) {
    const std::size_t vcount = mesh.positions.size() / 3;
    std::vector<std::int64_t> scratch(vcount * 3);
    mesh.normals.assign(vcount * 3, 0);
    const q3d::status s = q3d::compute_vertex_normals(
        mesh.positions.data(), static_cast<std::uint32_t>(vcount), mesh.indices.data(),
        static_cast<std::uint32_t>(mesh.indices.size() / 3), mesh.normals.data(), scratch.data());
    if (s != q3d::status::ok) compute_normals_double(mesh);
}

} // namespace q3d::sim
