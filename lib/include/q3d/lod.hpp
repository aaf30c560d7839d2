// q3d/lod.hpp - which level of detail to draw, from the model's projected size in pixels.
//
// The rule. A chain of levels (q3d-sim meshc --lods N) holds level 0, the full mesh, and levels
// 1..N-1, each simplified to about a quarter of the previous level's triangles. `full_px` is the
// projected diameter level 0 is made for (typically the frame's narrower side: the model filling the
// view). Level k is drawn while the model's projected diameter d (pixels) satisfies
//     full_px / 2^(k+1) < d <= full_px / 2^k,
// i.e. k = floor(log2(full_px / d)), clamped to 0..N-1. A quarter of the triangles at half the
// diameter (a quarter of the area) keeps the triangles' size in pixels, so the level changes where the
// picture can no longer show the finer level's triangles. d > full_px stays at level 0; d = 0 is the
// coarsest level.
//
// Examples (full_px 240, 3 levels): d = 240 or 200 -> 0; 120 (half the frame) -> 1; 60 -> 2; 10 -> 2.
//
// Integers only, constexpr, no heap: usable from firmware every frame.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"

namespace q3d {

// The level for a projected diameter `diameter_px` (see the rule above). Exact (no rounding: a
// comparison of d * 2^(k+1) with full_px in 64 bits, which cannot overflow for 32-bit inputs and
// k < 32). level_count 0 or 1 gives 0; full_px 0 gives 0.
[[nodiscard]] constexpr std::uint32_t pick_lod(std::uint32_t diameter_px, std::uint32_t full_px,
                                               std::uint32_t level_count) noexcept {
    std::uint32_t k = 0;
    while (k + 1 < level_count && k < 31 &&
           (std::uint64_t(diameter_px) << (k + 1)) <= std::uint64_t(full_px))
        ++k;
    return k;
}

// The projected diameter in pixels of a bounding sphere of `radius` whose centre is `depth` in front
// of the eye, for a perspective with cot(fov_y / 2) = `cot_half_fov` (the projection matrix's [1][1]
// entry, q3d/geometry/projection.hpp) on a frame `height_px` high: d = radius * cot_half_fov *
// height_px / depth. Format: q16_16 inputs, integer pixels out. Rounding: radius * cot_half_fov is
// truncated to q16_16, the quotient rounded down; the result is at most 1 + height_px / depth.raw()
// pixels below the exact value. Overflow: none for any input (radius * cot_half_fov < 2^62, then
// below 2^46 times a height clamped to 65535 < 2^62, in 64 bits); with radius < depth the result is
// below cot_half_fov * 65535 < 2^31. An eye inside or on the
// sphere (depth <= radius) gives 0xFFFFFFFF (the model covers the view: level 0); a radius <= 0 or a
// cot_half_fov <= 0 gives 0.
[[nodiscard]] constexpr std::uint32_t projected_diameter_px(q16_16 radius, q16_16 depth, q16_16 cot_half_fov,
                                                            std::uint32_t height_px) noexcept {
    if (radius.raw() <= 0 || cot_half_fov.raw() <= 0) return 0;
    if (depth.raw() <= radius.raw()) return 0xFFFFFFFFu;
    const std::uint64_t r_cot = (std::uint64_t(radius.raw()) * std::uint64_t(cot_half_fov.raw())) >> 16;  // q16_16
    return static_cast<std::uint32_t>(r_cot * (height_px > 0xFFFFu ? 0xFFFFu : height_px) / std::uint64_t(depth.raw()));
}

} // namespace q3d
