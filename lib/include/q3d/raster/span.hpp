// q3d/raster/span.hpp - what the rasterizer hands to a span shader.
//
// The rasterizer turns a screen triangle into spans: for each covered row y, the pixels [x0, x1)
// (already clipped to the target's bounds), plus the start values at the first pixel centre and the
// per-pixel steps of depth and of NV generic varyings. A span shader is any callable
//     void operator()(const span<NV>& s);
// It owns the target and the depth buffer it writes; the rasterizer knows neither. Within one triangle
// the steps are the same for every span; start values are evaluated from the triangle's plane
// equations at (x0 + 0.5, y + 0.5) so they do not depend on where a band starts (bands stay
// bit-identical to full frames).
#pragma once
#include <cstdint>
#include <type_traits>

namespace q3d {

// Varyings are 16-bit quantities given at the vertices as int32 raw values with |v| <= 32767 (a q2_14
// normal component, an 8.8 intensity, ...). Along spans they carry 16 more fraction bits.
inline constexpr int varying_frac_bits = 16;
// Depth: 0 at the near plane, 65535 at the far plane; along spans, 16.16 in a uint32 (modular steps).
inline constexpr int depth_frac_bits = 16;

template <int NV>
struct screen_vertex {
    static_assert(NV >= 0 && NV <= 8, "at most 8 varyings");
    std::int32_t x, y;       // frame position in subpixel units (raster_config::sub_bits fraction bits)
    std::uint16_t z;         // depth
    std::int32_t v[NV > 0 ? NV : 1];
};

// Steps are applied modulo 2^32: add them as uint32 (z += uint32(dz), v += uint32(dv)), never as
// int32, since a steep plane's step may wrap while the values at covered pixels stay in range.
template <int NV>
struct span {
    int y, x0, x1;           // pixels [x0, x1) of row y; x0 < x1
    std::uint32_t z;         // depth at pixel centre x0, 16.16
    std::int32_t dz;         // depth step per pixel, 16.16
    std::int32_t v[NV > 0 ? NV : 1];   // varyings at pixel centre x0, value << 16
    std::int32_t dv[NV > 0 ? NV : 1];  // per-pixel steps, value << 16
};

// A span shader may declare `static constexpr bool uses_depth = false;` to tell the rasterizer it
// never reads span::z / span::dz: the depth plane is then not set up at all (z and dz are 0), so a
// scene without depth pays nothing for it, not even per triangle. Shaders without the member get depth.
template <class Shader, class = void>
struct span_uses_depth : std::true_type {};
template <class Shader>
struct span_uses_depth<Shader, std::void_t<decltype(Shader::uses_depth)>>
    : std::bool_constant<static_cast<bool>(Shader::uses_depth)> {};
template <class Shader>
inline constexpr bool span_uses_depth_v = span_uses_depth<std::remove_cv_t<std::remove_reference_t<Shader>>>::value;

} // namespace q3d
