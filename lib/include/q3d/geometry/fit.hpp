// q3d/geometry/fit.hpp - framing a mesh: its bounding sphere fitted to the view, whatever its units.
//
// A mesh's image should not depend on the unit its file was written in. The raw q2_14 positions
// already hold the whole shape; `mesh::scale` only says how many object units one 1.0 is. Framing
// therefore reads the raw positions only and never `scale`:
//
//   bounding_sphere b;  mesh_bounding_sphere(mesh, b);       // once per mesh (a pass over vertices)
//   framing f;          frame_mesh(b, fov_y, aspect, fill, f); // model fit, camera distance, depth range
//   look_at({0, 0, f.distance}, {0, 0, 0}, {0, 1, 0}, view);   // any camera f.distance from the origin
//   perspective(fov_y, aspect, f.near_plane, f.far_plane, proj);
//   draw_transform xf = make_fitted_transform(f, turn, view, proj);  // turn: any rotation of the model
//
// After the fit, the model's bounding sphere is the unit sphere at the origin: every view-space length
// is in bounding radii (point lights, camera distances and the position varyings' +-2^(15-F) range
// see these units). Two meshes with the same raw positions give bit-identical images at any `scale`
// (tests/scene/test_fit.cpp renders one at scales 1e-6 .. 1e6).
//
// Formats and rounding:
//   bounding_sphere   centre = the bounding box's midpoint, exact, in half q2_14 steps (2^-15);
//                     radius = the largest distance from it to a vertex, rounded up to a half step, so
//                     every vertex lies inside. Not the smallest enclosing sphere: at most sqrt(3) times
//                     its radius (a long thin diagonal), equal to it for boxes and symmetric meshes.
//   fit matrix        s = 1 / radius and t = -centre / radius in q16_16, each rounded once to nearest:
//                     a fitted coordinate is within 2^-17 * (1 + |p|) of exact (|p| < 2 the raw value).
//                     Measured (tests/scene/test_fit.cpp, 2000 seeded random clouds): no vertex more
//                     than 3e-5 outside the unit sphere after transform_point (bound 4 * 2^-17 * sqrt(3)).
//   distance          sqrt(1 + (g / fill)^2) in q16_16, g = cot(fov_y / 2) over the narrower side
//                     (times 1/aspect when the frame is taller than wide): the camera distance at which
//                     the unit sphere's silhouette spans `fill` of the narrower half-extent. From the
//                     q16_16 focal length (projection.hpp: 0.5 LSB + f 2^-27), one rounded division and
//                     a square root rounded to nearest; within 1 + (0.5 + f 2^-27) / (a fill) LSB,
//                     a = min(aspect, 1) (tests/scene/test_fit.cpp against double: every 97th fov).
//   near / far        (distance - 1) / 2 and distance + 2: the sphere lies strictly inside, at any turn.
// Overflow: a mesh whose vertices all coincide (or lie within half a q2_14 step) has no size to fit
// and a fill or field of view that puts the camera beyond q16_16 has no distance: status::bad_argument.
// Cost: per-mesh and per-draw setup (64-bit multiplies, one 64-bit square root); never per pixel.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/mat.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/mesh.hpp"
#include "q3d/status.hpp"

namespace q3d {

// In half q2_14 steps (value = x / 32768): the box midpoint of raw positions is exact in these units.
struct bounding_sphere {
    std::int32_t center[3]{};   // |center| <= 65536
    std::uint32_t radius = 0;   // <= 2 * 65536 * sqrt(3)
};

struct framing {
    mat4 fit = identity4();         // raw q2_14 position -> the unit sphere at the origin
    q16_16 distance = q16_16::one();  // camera distance from the origin, in bounding radii
    q16_16 near_plane = q16_16::one(), far_plane = q16_16::one();
};

namespace detail {
constexpr std::int32_t min32(std::int32_t a, std::int32_t b) { return a < b ? a : b; }
constexpr std::int32_t max32(std::int32_t a, std::int32_t b) { return a > b ? a : b; }
// round(num / den) for den > 0, ties away from zero, exact in 64 bits.
constexpr std::int64_t div_round(std::int64_t num, std::int64_t den) {
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}
} // namespace detail

// status::bad_argument for a mesh without positions or vertices (out untouched).
[[nodiscard]] constexpr status mesh_bounding_sphere(const mesh& m, bounding_sphere& out) {
    if (m.positions == nullptr || m.vertex_count == 0) return status::bad_argument;
    std::int32_t lo[3] = {32767, 32767, 32767}, hi[3] = {-32768, -32768, -32768};
    for (std::uint32_t i = 0; i < m.vertex_count; ++i) {
        const std::int16_t* p = m.positions + 3 * std::size_t(i);
        for (int c = 0; c < 3; ++c) {
            lo[c] = detail::min32(lo[c], p[c]);
            hi[c] = detail::max32(hi[c], p[c]);
        }
    }
    bounding_sphere b{};
    for (int c = 0; c < 3; ++c) b.center[c] = lo[c] + hi[c];
    std::uint64_t r2 = 0;  // in (2^-15)^2: three squares of <= 2^17, below 2^36
    for (std::uint32_t i = 0; i < m.vertex_count; ++i) {
        const std::int16_t* p = m.positions + 3 * std::size_t(i);
        std::uint64_t d2 = 0;
        for (int c = 0; c < 3; ++c) {
            const std::int64_t d = 2 * std::int64_t(p[c]) - b.center[c];
            d2 += static_cast<std::uint64_t>(d * d);
        }
        r2 = d2 > r2 ? d2 : r2;
    }
    std::uint32_t r = isqrt64(r2);
    if (std::uint64_t(r) * r < r2) ++r;  // round up: every vertex inside
    b.radius = r;
    out = b;
    return status::ok;
}

// The matrix taking raw q2_14 positions (as values, raw / 16384) into the unit sphere at the origin:
// diag(s, s, s) plus the translation t (see the top of the file). bad_argument for a sphere of radius
// below one q2_14 step, or one too small for its offset from the origin (t beyond q16_16).
[[nodiscard]] constexpr status fit_matrix(const bounding_sphere& b, mat4& out) {
    if (b.radius < 2) return status::bad_argument;
    // value(radius) = radius / 2^15, so s = 2^15 / radius: q16_16 raw 2^31 / radius (<= 2^30).
    const std::int64_t s = detail::div_round(std::int64_t(1) << 31, b.radius);
    mat4 r = scale_matrix(q16_16::from_raw(static_cast<std::int32_t>(s)));
    for (int c = 0; c < 3; ++c) {
        const std::int64_t t = detail::div_round(-std::int64_t(b.center[c]) * 65536, b.radius);
        if (t > INT32_MAX || t < INT32_MIN) return status::bad_argument;
        r.m[c][3] = q16_16::from_raw(static_cast<std::int32_t>(t));
    }
    out = r;
    return status::ok;
}

// The camera distance at which the unit sphere's silhouette spans `fill` (0 < fill <= 1) of the
// narrower half of a perspective(fov_y, aspect, ...) view. bad_argument for a field of view outside
// 1..32767, aspect <= 0, fill outside (0, 1], or a distance beyond q16_16.
[[nodiscard]] inline status framing_distance(binary_angle fov_y, q16_16 aspect, q16_16 fill, q16_16& out) {
    if (aspect.raw() <= 0 || fill.raw() <= 0 || fill.raw() > 65536) return status::bad_argument;
    q16_16 f{};
    if (focal_length(fov_y, f) != status::ok) return status::bad_argument;
    // g = f / (a fill) in q16_16, a = min(aspect, 1) (the horizontal cotangent when the frame is taller
    // than wide), one rounding: f < 2^31, so f 2^32 < 2^63; a fill >= 2^-32.
    const std::int64_t a = aspect.raw() < 65536 ? aspect.raw() : 65536;
    const std::int64_t g = detail::div_round(std::int64_t(f.raw()) << 32, a * fill.raw());
    if (g >= (std::int64_t(1) << 31)) return status::bad_argument;
    // (d * 2^16)^2 = 2^32 + g^2, rounded to nearest through floor(sqrt(4x)) = floor(2 sqrt(x)).
    const std::uint64_t x = (std::uint64_t(1) << 32) + std::uint64_t(g) * std::uint64_t(g);
    const std::uint64_t d = (std::uint64_t(isqrt64(4 * x)) + 1) / 2;
    if (d > INT32_MAX) return status::bad_argument;
    out = q16_16::from_raw(static_cast<std::int32_t>(d));
    return status::ok;
}

// fit_matrix + framing_distance + a depth range: everything but the camera's direction.
[[nodiscard]] inline status frame_mesh(const bounding_sphere& b, binary_angle fov_y, q16_16 aspect, q16_16 fill,
                                       framing& out) {
    framing r{};
    if (fit_matrix(b, r.fit) != status::ok) return status::bad_argument;
    if (framing_distance(fov_y, aspect, fill, r.distance) != status::ok) return status::bad_argument;
    const std::int32_t d = r.distance.raw();  // > 1.0, < 2^31
    r.near_plane = q16_16::from_raw((d - 65536) / 2 > 0 ? (d - 65536) / 2 : 1);
    if (d > INT32_MAX - 2 * 65536) return status::bad_argument;
    r.far_plane = q16_16::from_raw(d + 2 * 65536);
    out = r;
    return status::ok;
}

// make_transform's counterpart for a framed mesh: model_view = view * turn * fit, mvp = projection *
// model_view. The mesh's `scale` is not read (that is what makes the image unit-independent); `turn`
// is any rotation (or other model matrix) applied about the sphere's centre, in bounding radii.
[[nodiscard]] constexpr draw_transform make_fitted_transform(const framing& f, const mat4& turn, const mat4& view,
                                                             const mat4& projection) {
    draw_transform t{};
    t.model_view = view * (turn * f.fit);
    t.mvp = projection * t.model_view;
    return t;
}

} // namespace q3d
