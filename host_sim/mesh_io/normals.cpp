// host_sim/mesh_io/normals.cpp - area-weighted vertex normals from the fitted integer positions.
#include "mesh_io/normals.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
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

namespace q3d::sim {

namespace {

struct face_normal {
    double x, y, z;  // the cross product of the q2_14 edges: its length is twice the area
};

face_normal face_of(const host_mesh& m, std::size_t t) {
    const auto& p = m.positions;
    const std::size_t a = m.indices[t * 3], b = m.indices[t * 3 + 1], c = m.indices[t * 3 + 2];
    double e1[3], e2[3];
    for (std::size_t k = 0; k < 3; ++k) {
        e1[k] = double(p[b * 3 + k] - p[a * 3 + k]);
        e2[k] = double(p[c * 3 + k] - p[a * 3 + k]);
    }
    return {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
}

double length(const face_normal& n) { return std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z); }

} // namespace

bool compute_creased_normals(host_mesh& mesh, double crease_degrees, std::size_t max_vertices) {
    const std::size_t vcount = mesh.positions.size() / 3, tcount = mesh.indices.size() / 3;
    std::vector<face_normal> faces(tcount);
    for (std::size_t t = 0; t < tcount; ++t) faces[t] = face_of(mesh, t);
    std::vector<std::vector<std::uint32_t>> around(vcount);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        around[mesh.indices[i]].push_back(static_cast<std::uint32_t>(i / 3));
    const double cos_limit = std::cos(crease_degrees * 3.14159265358979323846 / 180.0);
    // Per corner: the vertex and its normal; corners with equal (vertex, normal) share an output vertex.
    std::vector<std::int16_t> positions, normals;
    std::vector<std::uint8_t> colours;
    std::vector<std::uint16_t> indices(mesh.indices.size());
    std::vector<std::vector<std::pair<std::array<std::int16_t, 3>, std::uint32_t>>> made(vcount);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const std::uint32_t v = mesh.indices[i];
        const face_normal& own = faces[i / 3];
        const double own_len = length(own);
        face_normal sum{0, 0, 0};
        for (std::uint32_t f : around[v]) {
            const face_normal& n = faces[f];
            const double l = length(n);
            const bool sharp = own_len == 0 || l == 0 || (n.x * own.x + n.y * own.y + n.z * own.z) < cos_limit * l * own_len;
            if (f != i / 3 && sharp) continue;
            sum = {sum.x + n.x, sum.y + n.y, sum.z + n.z};
        }
        const double len = length(sum);
        const std::array<std::int16_t, 3> q =
            len == 0 ? std::array<std::int16_t, 3>{0, 0, 16384}
                     : std::array<std::int16_t, 3>{to_q2_14(sum.x / len), to_q2_14(sum.y / len), to_q2_14(sum.z / len)};
        std::uint32_t out = ~0u;
        for (const auto& [n, index] : made[v])
            if (n == q) out = index;
        if (out == ~0u) {
            out = static_cast<std::uint32_t>(positions.size() / 3);
            if (out >= max_vertices) return false;
            made[v].push_back({q, out});
            positions.insert(positions.end(), &mesh.positions[v * 3], &mesh.positions[v * 3] + 3);
            normals.insert(normals.end(), q.begin(), q.end());
            if (!mesh.colors.empty()) colours.insert(colours.end(), &mesh.colors[v * 3], &mesh.colors[v * 3] + 3);
        }
        indices[i] = static_cast<std::uint16_t>(out);
    }
    mesh.positions.swap(positions);
    mesh.normals.swap(normals);
    mesh.colors.swap(colours);
    mesh.indices.swap(indices);
    return true;
}

} // namespace q3d::sim
