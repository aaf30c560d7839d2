// Area-weighted vertex normals (see q3d/geometry/normals.hpp).
#include "q3d/geometry/normals.hpp"

#include <cstddef>
#include <cstdint>

#include "q3d/geometry/wide.hpp"
#include "q3d/normal.hpp"

namespace q3d {

namespace {

constexpr std::uint32_t block_vertices = 32;

status validate(const std::int16_t* positions, std::uint32_t vertex_count, const std::uint16_t* indices,
                std::uint32_t triangle_count, const std::int16_t* out) {
    if (vertex_count > 65536u || triangle_count > max_normal_triangles) return status::bad_argument;
    if (vertex_count > 0 && (positions == nullptr || out == nullptr)) return status::bad_argument;
    if (triangle_count > 0 && indices == nullptr) return status::bad_argument;
    for (std::size_t i = 0; i < 3 * std::size_t(triangle_count); ++i)
        if (indices[i] >= vertex_count) return status::bad_argument;
    return status::ok;
}

// (p1 - p0) x (p2 - p0): differences < 2^16, so each component is below 2^33.
void face_normal(const std::int16_t* positions, const std::uint16_t* tri, std::int64_t n[3]) {
    const std::int16_t* p0 = positions + 3 * std::size_t(tri[0]);
    const std::int16_t* p1 = positions + 3 * std::size_t(tri[1]);
    const std::int16_t* p2 = positions + 3 * std::size_t(tri[2]);
    const std::int64_t a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const std::int64_t b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
}

void write_normal(const std::int64_t sum[3], std::int16_t* out) {
    std::int32_t n[3]{};
    if (!geo::normalize_wide(sum[0], sum[1], sum[2], normal_frac_bits, n)) {
        n[0] = normal_default.x.raw();
        n[1] = normal_default.y.raw();
        n[2] = normal_default.z.raw();
    }
    for (int k = 0; k < 3; ++k) out[k] = static_cast<std::int16_t>(n[k]);  // |n| <= 16384
}

// Sums for vertices [first, first + count) into acc (3 * count), one pass over the triangles.
void accumulate(const std::int16_t* positions, const std::uint16_t* indices, std::uint32_t triangle_count,
                std::uint32_t first, std::uint32_t count, std::int64_t* acc) {
    for (std::size_t i = 0; i < 3 * std::size_t(count); ++i) acc[i] = 0;
    for (std::uint32_t t = 0; t < triangle_count; ++t) {
        const std::uint16_t* tri = indices + 3 * std::size_t(t);
        bool touches = false;
        for (int k = 0; k < 3; ++k) touches = touches || (tri[k] >= first && tri[k] - first < count);
        if (!touches) continue;
        std::int64_t n[3]{};
        face_normal(positions, tri, n);
        for (int k = 0; k < 3; ++k) {
            if (tri[k] < first || tri[k] - first >= count) continue;
            std::int64_t* a = acc + 3 * std::size_t(tri[k] - first);
            a[0] += n[0];
            a[1] += n[1];
            a[2] += n[2];
        }
    }
}

} // namespace

status compute_vertex_normals(const std::int16_t* positions, std::uint32_t vertex_count, const std::uint16_t* indices,
                              std::uint32_t triangle_count, std::int16_t* out_normals, std::int64_t* scratch) {
    const status s = validate(positions, vertex_count, indices, triangle_count, out_normals);
    if (s != status::ok) return s;
    if (scratch != nullptr) {
        accumulate(positions, indices, triangle_count, 0, vertex_count, scratch);
        for (std::uint32_t v = 0; v < vertex_count; ++v) write_normal(scratch + 3 * std::size_t(v), out_normals + 3 * std::size_t(v));
        return status::ok;
    }
    std::int64_t block[3 * block_vertices];
    for (std::uint32_t first = 0; first < vertex_count; first += block_vertices) {
        const std::uint32_t count = vertex_count - first < block_vertices ? vertex_count - first : block_vertices;
        accumulate(positions, indices, triangle_count, first, count, block);
        for (std::uint32_t v = 0; v < count; ++v)
            write_normal(block + 3 * std::size_t(v), out_normals + 3 * std::size_t(first + v));
    }
    return status::ok;
}

} // namespace q3d
