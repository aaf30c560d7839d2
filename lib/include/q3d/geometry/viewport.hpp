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

// outcode(view_volume_planes(vp, g), v), the same bits, from 4 products instead of 24 (the planes'
// zero coefficients skipped): the per-vertex outcode of the draw loop.
[[nodiscard]] constexpr unsigned view_outcode(const viewport& vp, const guard_band& g, const vec4_16& v) {
    const std::int64_t x = std::int64_t(vp.width) * v.x.raw(), y = std::int64_t(vp.height) * v.y.raw();
    const std::int64_t kw = std::int64_t(g.kx) * v.w.raw(), hw = std::int64_t(g.ky) * v.w.raw();
    const std::int64_t z = v.z.raw(), w = v.w.raw();
    return unsigned(z < 0) | unsigned(w - z < 0) << 1 | unsigned(x + kw < 0) << 2 | unsigned(kw - x < 0) << 3 |
           unsigned(y + hw < 0) << 4 | unsigned(hw - y < 0) << 5;
}

// A vertex position in subpixel units and its depth (the projection of project_vertex).
struct screen_position {
    std::int32_t x = 0, y = 0;
    std::uint16_t z = 0;
};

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
    const bool between = p.z.raw() >= 0 && p.z.raw() <= p.w.raw();  // the near and far planes
    std::int64_t z = !geo::has_hardware_divide && between ? geo::depth_ratio_split(p.z.raw(), p.w.raw())
                                                          : round_half_up_div(std::int64_t(p.z.raw()) * 65535, w);
    z = z < 0 ? 0 : (z > 65535 ? 65535 : z);
    const std::int64_t lim = max_vertex_raw(sub_bits);
    out.x = static_cast<std::int32_t>(sx < -lim ? -lim : (sx > lim ? lim : sx));
    out.y = static_cast<std::int32_t>(sy < -lim ? -lim : (sy > lim ? lim : sy));
    out.z = static_cast<std::uint16_t>(z);
    return true;
}

// A screen vertex from its projected position and varyings.
template <int NV>
[[nodiscard]] constexpr screen_vertex<NV> make_screen_vertex(const screen_position& p, const std::int32_t* v) {
    screen_vertex<NV> out{};
    out.x = p.x;
    out.y = p.y;
    out.z = p.z;
    for (int k = 0; k < NV; ++k) out.v[k] = v[k];
    return out;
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
