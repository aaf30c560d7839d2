// q3d/geometry/viewport.hpp - viewport mapping, the guard band, and the perspective divide.
//
// Mapping (conventions in q3d.hpp): NDC x = X/W in [-1, 1] maps to frame pixels [vx, vx + width],
// NDC y up maps to screen y down: y = +1 is the top edge vy. Screen (0,0) is the top-left corner of the
// top-left pixel, pixel centres at +0.5. Positions leave in subpixel units (S = 2^sub_bits):
//     sx = vx*S + round((W + X) * width  * S / (2W))
//     sy = vy*S + round((W - Y) * height * S / (2W))
//     z  = clamp(round(Z * 65535 / W), 0, 65535)          (0 at the near plane, 65535 at the far plane)
// each an exact 64-bit division rounded to nearest, ties toward +infinity (per-vertex work).
//
// Depth precision: the 16-bit value is linear in NDC depth Z/W, so its step in view-space distance d
// is about d^2 * (far - near) / (far * near * 65535) under perspective (near 0.1, far 100: 0.00015 at
// d = 1, 1.5 at d = 100) and (far - near) / 65535 everywhere under orthographic projection. The q16_16
// clip coordinates add their own rounding: one raw LSB of Z is 65535 / W_raw depth steps (about 10 at
// W = 0.1, 1 at W = 1.0), so scenes whose near plane sits at >= 1 unit get the full 16 bits.
//
// Guard band: the rasterizer accepts vertices within its square [-R, R]^2 pixels, R =
// max_coord_range(sub_bits) (raster/config.hpp). The planes width*|X| <= kx*W and height*|Y| <= ky*W
// bound the viewport-centred band [cx - kx/2, cx + kx/2] x [cy - ky/2, cy + ky/2] (cx, cy the viewport
// centre); make_guard_band picks the largest kx, ky that keep it inside [-R, R]^2, so only triangles
// reaching past R are cut. Clipped vertices can overshoot their plane by rounding (clip.hpp: a fraction
// of a pixel); the rasterizer accepts R + 1 pixels for that, and project_vertex clamps to that as a
// last safety net, so no coordinate outside the rasterizer's range can ever reach it.
#pragma once
#include <cstdint>
#include <utility>

#include "q3d/geometry/clip.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/wide.hpp"
#include "q3d/raster/config.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

struct viewport {
    int x = 0, y = 0;           // frame pixel of the viewport's top-left corner
    int width = 0, height = 0;  // pixels
    [[nodiscard]] constexpr rect bounds() const { return {x, y, x + width, y + height}; }
};

// The largest |frame coordinate| in pixels of the guard band (the rasterizer's R).
[[nodiscard]] constexpr int guard_limit_pixels(int sub_bits) { return max_coord_range(sub_bits); }

// The guard-band coefficients: inside when width*|X| <= kx*W and height*|Y| <= ky*W.
struct guard_band {
    std::int32_t kx = 0, ky = 0;
};

// status::bad_argument for a non-positive size or a sub_bits the rasterizer rejects;
// status::viewport_too_large when the band cannot even hold the viewport inside the limit.
[[nodiscard]] constexpr status make_guard_band(int sub_bits, const viewport& vp, guard_band& out) {
    if (vp.width <= 0 || vp.height <= 0) return status::bad_argument;
    const status s = validate_viewport(sub_bits, vp.width, vp.height);
    if (s != status::ok) return s;
    const std::int64_t limit2 = 2 * std::int64_t(guard_limit_pixels(sub_bits));
    const std::int64_t cx2 = 2 * std::int64_t(vp.x) + vp.width;  // twice the centre
    const std::int64_t cy2 = 2 * std::int64_t(vp.y) + vp.height;
    const std::int64_t kx = limit2 - (cx2 < 0 ? -cx2 : cx2);
    const std::int64_t ky = limit2 - (cy2 < 0 ? -cy2 : cy2);
    if (kx < vp.width || ky < vp.height) return status::viewport_too_large;
    out.kx = static_cast<std::int32_t>(kx);
    out.ky = static_cast<std::int32_t>(ky);
    return status::ok;
}

// The six planes in the order near, far, left, right, bottom, top (outcode bits 0..5).
[[nodiscard]] constexpr clip_planes view_volume_planes(const viewport& vp, const guard_band& g) {
    clip_planes p{};
    p.plane[0] = {0, 0, 1, 0};                 // Z >= 0
    p.plane[1] = {0, 0, -1, 1};                // Z <= W
    p.plane[2] = {vp.width, 0, 0, g.kx};       // width*X >= -kx*W
    p.plane[3] = {-vp.width, 0, 0, g.kx};      // width*X <=  kx*W
    p.plane[4] = {0, vp.height, 0, g.ky};      // height*Y >= -ky*W
    p.plane[5] = {0, -vp.height, 0, g.ky};     // height*Y <=  ky*W
    p.count = 6;
    return p;
}

namespace geo {

// The sign of c1 * X + c2 * W (bit i of a plane test) without a 64-bit product, for 0 <= c1, c2 with
// c1 + c2 <= 2^15 (plane_pair_fits32): X = Xh * 2^16 + Xl (Xh signed, Xl in [0, 2^16)), likewise W, so
// c1*X + c2*W = 2^16 * H + L with H = c1*Xh + c2*Wh (|H| <= 2^30) and L = c1*Xl + c2*Wl in [0, 2^31);
// and 2^16 H + L < 0 exactly when H + floor(L / 2^16) < 0. For the other side, c2*W - c1*X, L lies in
// (-2^31, 2^31) and the same test holds with an arithmetic shift (floor). Exact for every X, W.
struct plane_halves {
    std::int32_t h, l;
};
[[nodiscard]] constexpr plane_halves halves_times(std::int32_t c, std::int32_t v) {
    return {c * (v >> 16), c * static_cast<std::int32_t>(static_cast<std::uint32_t>(v) & 0xFFFFu)};
}
[[nodiscard]] constexpr bool sum_negative(plane_halves a, plane_halves b) { return a.h + b.h + ((a.l + b.l) >> 16) < 0; }
[[nodiscard]] constexpr bool difference_negative(plane_halves a, plane_halves b) {
    return a.h - b.h + ((a.l - b.l) >> 16) < 0;
}
[[nodiscard]] constexpr bool plane_pair_fits32(std::int32_t c1, std::int32_t c2) {
    return c1 >= 0 && c2 >= 0 && c1 + c2 <= 32768;
}

} // namespace geo

// outcode(view_volume_planes(vp, g), v), the same bits, from 4 products instead of 24 (the planes'
// zero coefficients skipped): the per-vertex outcode of the draw loop. Where the CPU has no long
// multiply the four side planes take 32-bit products only (geo::sum_negative: 8 MULS) whenever the
// coefficients allow it, which every checked viewport does (width, height <= R <= 8192 and
// kx, ky <= 2R - width, so each pair sums to at most 2R <= 16384, make_guard_band); the 64-bit form
// otherwise. Both are exact: tests/geometry/test_band_frame.cpp checks each against outcode().
[[nodiscard]] constexpr unsigned view_outcode_wide(const viewport& vp, const guard_band& g, const vec4_16& v) {
    const std::int64_t x = std::int64_t(vp.width) * v.x.raw(), y = std::int64_t(vp.height) * v.y.raw();
    const std::int64_t kw = std::int64_t(g.kx) * v.w.raw(), hw = std::int64_t(g.ky) * v.w.raw();
    const std::int64_t z = v.z.raw(), w = v.w.raw();
    return unsigned(z < 0) | unsigned(w - z < 0) << 1 | unsigned(x + kw < 0) << 2 | unsigned(kw - x < 0) << 3 |
           unsigned(y + hw < 0) << 4 | unsigned(hw - y < 0) << 5;
}
[[nodiscard]] constexpr unsigned view_outcode_split(const viewport& vp, const guard_band& g, const vec4_16& v) {
    const geo::plane_halves x = geo::halves_times(vp.width, v.x.raw()), y = geo::halves_times(vp.height, v.y.raw());
    const geo::plane_halves kw = geo::halves_times(g.kx, v.w.raw()), hw = geo::halves_times(g.ky, v.w.raw());
    return unsigned(v.z.raw() < 0) | unsigned(v.z.raw() > v.w.raw()) << 1 | unsigned(geo::sum_negative(x, kw)) << 2 |
           unsigned(geo::difference_negative(kw, x)) << 3 | unsigned(geo::sum_negative(y, hw)) << 4 |
           unsigned(geo::difference_negative(hw, y)) << 5;
}
[[nodiscard]] constexpr unsigned view_outcode(const viewport& vp, const guard_band& g, const vec4_16& v) {
    if (!geo::has_long_multiply && geo::plane_pair_fits32(vp.width, g.kx) && geo::plane_pair_fits32(vp.height, g.ky))
        return view_outcode_split(vp, g, v);
    return view_outcode_wide(vp, g, v);
}

// A vertex position in subpixel units and its depth (the projection of project_vertex).
struct screen_position {
    std::int32_t x = 0, y = 0;
    std::uint16_t z = 0;
};

namespace geo {

// clamp(round_half_up(Z * 65535 / W), 0, 65535) for W > 0: the depth of project_position.
[[nodiscard]] constexpr std::uint16_t depth_of(std::int32_t z, std::int32_t w) {
    const bool between = z >= 0 && z <= w;  // the near and far planes
    std::int64_t d = !has_hardware_divide && between ? depth_ratio_split(z, w)
                                                     : round_half_up_div(std::int64_t(z) * 65535, std::int64_t(w));
    d = d < 0 ? 0 : (d > 65535 ? 65535 : d);
    return static_cast<std::uint16_t>(d);
}

[[nodiscard]] constexpr std::int32_t clamp_vertex_raw(std::int64_t v, std::int32_t lim) {
    return static_cast<std::int32_t>(v < -lim ? -lim : (v > lim ? lim : v));
}

} // namespace geo

// Perspective divide and viewport mapping of one clip-space position. Returns false when W <= 0 (only
// a degenerate input reaches that after clipping: then the polygon is not drawn).
[[nodiscard]] constexpr bool project_position(const vec4_16& p, const viewport& vp, int sub_bits,
                                              screen_position& out) {
    const std::int64_t w = p.w.raw();
    if (w <= 0) return false;
    const std::int64_t S = std::int64_t(1) << sub_bits;
    // |W +- X| < 2^33, width * S < 2^22: products < 2^55.
    const std::int64_t sx = std::int64_t(vp.x) * S + round_half_up_div((w + p.x.raw()) * (vp.width * S), 2 * w);
    const std::int64_t sy = std::int64_t(vp.y) * S + round_half_up_div((w - p.y.raw()) * (vp.height * S), 2 * w);
    const std::int32_t lim = max_vertex_raw(sub_bits);
    out.x = geo::clamp_vertex_raw(sx, lim);
    out.y = geo::clamp_vertex_raw(sy, lim);
    out.z = geo::depth_of(p.z.raw(), p.w.raw());
    return true;
}

// The per-draw constants of project_position's 32-bit path: with Kx = width * S and Ky = height * S,
// (W + X) * Kx fits int32 exactly when |W + X| <= INT32_MAX / Kx (likewise y), and 2W fits when
// W < 2^30; then the rounded divisions are int32 ones (math/intdiv.hpp: the same exactly rounded
// quotient as the 64-bit form, so the same position; one __aeabi_idivmod each on a Cortex-M0 instead
// of a 64-bit product and a division). At 240x240 and sub_bits 4 that holds for |W +- X| < 8.5 units.
// Made only from a checked viewport (make_guard_band: |x|, |y|, width, height <= R), so x * S fits.
struct projection32 {
    viewport vp;
    int sub_bits = 0;
    std::int32_t kx = 0, ky = 0;            // width * S, height * S
    std::int32_t limit_x = 0, limit_y = 0;  // largest |W + X|, |W - Y| of the 32-bit path (0: never)
    std::int32_t origin_x = 0, origin_y = 0, lim = 0;
};

[[nodiscard]] constexpr projection32 make_projection32(const viewport& vp, int sub_bits) {
    projection32 p{};
    p.vp = vp;
    p.sub_bits = sub_bits;
    if (validate_viewport(sub_bits, vp.width, vp.height) != status::ok) return p;
    const std::int32_t r = max_coord_range(sub_bits);
    if (vp.x < -r || vp.x > r || vp.y < -r || vp.y > r) return p;
    p.kx = vp.width << sub_bits;
    p.ky = vp.height << sub_bits;
    p.limit_x = INT32_MAX / p.kx;
    p.limit_y = INT32_MAX / p.ky;
    p.origin_x = vp.x * (std::int32_t(1) << sub_bits);
    p.origin_y = vp.y * (std::int32_t(1) << sub_bits);
    p.lim = max_vertex_raw(sub_bits);
    return p;
}

// project_position(p, pc.vp, pc.sub_bits, out), the same result, through the 32-bit path when it
// applies (see projection32).
[[nodiscard]] constexpr bool project_position(const vec4_16& p, const projection32& pc, screen_position& out) {
    const std::int32_t w = p.w.raw();
    const std::int64_t ax = std::int64_t(w) + p.x.raw(), ay = std::int64_t(w) - p.y.raw();
    if (w <= 0 || w >= (1 << 30) || ax < -pc.limit_x || ax > pc.limit_x || ay < -pc.limit_y || ay > pc.limit_y)
        return project_position(p, pc.vp, pc.sub_bits, out);
    const std::int32_t sx = pc.origin_x + round_half_up_div(static_cast<std::int32_t>(ax) * pc.kx, 2 * w);
    const std::int32_t sy = pc.origin_y + round_half_up_div(static_cast<std::int32_t>(ay) * pc.ky, 2 * w);
    out.x = geo::clamp_vertex_raw(sx, pc.lim);
    out.y = geo::clamp_vertex_raw(sy, pc.lim);
    out.z = geo::depth_of(p.z.raw(), w);
    return true;
}

// A screen vertex from its projected position and varyings.
namespace detail {
template <int NV, int... I>
[[nodiscard]] constexpr screen_vertex<NV> screen_vertex_of(const screen_position& p, const std::int32_t* v,
                                                          std::integer_sequence<int, I...>) {
    if constexpr (sizeof...(I) == 0) {
        (void)v;
        return {p.x, p.y, p.z, {0}};  // every element named: no zero fill of the whole object
    } else {
        return {p.x, p.y, p.z, {v[I]...}};
    }
}
} // namespace detail

// Built whole, element by element: `screen_vertex<NV> out{}` then stores was a memset call per vertex
// on the Cortex-M0.
template <int NV>
[[nodiscard]] constexpr screen_vertex<NV> make_screen_vertex(const screen_position& p, const std::int32_t* v) {
    return detail::screen_vertex_of<NV>(p, v, std::make_integer_sequence<int, NV>{});
}

// Perspective divide and viewport mapping of one clipped vertex (project_position plus the varyings).
template <int NV>
[[nodiscard]] constexpr bool project_vertex(const clip_vertex<NV>& c, const viewport& vp, int sub_bits,
                                            screen_vertex<NV>& out) {
    screen_position p{};
    if (!project_position(c.pos, vp, sub_bits, p)) return false;
    out = make_screen_vertex<NV>(p, c.v);
    return true;
}

} // namespace q3d
