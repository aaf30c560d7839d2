// q3d/shade/evaluate.hpp - the lighting formula of light.hpp at one point. PER-PIXEL code: 32-bit
// operations only (16x16->32 and 32x32->32 multiplies, no division, no 64-bit).
//
// light_at<Features>(lt, spec, n, p) with
//   n     the unit normal, q2_14 (normalize_n of the interpolated normal);
//   p     the view-space position in 2^-(position_frac_bits + 8) units (read only with point lights
//         or a local viewer; see varyings.hpp);
//   spec  the t^n table of the material's shininess (read only with feature_specular).
// Per light: d = max(0, N.L) and s = (N.L > 0 ? max(0, N.H) : 0)^n, then
//   I_c += (kd_c * d) >> 7 + (ks_c * s) >> 7          (kd, ks 8.8; d, s 1.15; I 8.16)
// so each term is at most 2^24 and the sum of ambient plus 2 * 16 lights stays below 2^30: the
// saturation at the end never sees a wrapped value. The specular term is gated by N.L > 0 (no
// highlight on the unlit side), as in the reference.
// Local vectors: L = normalize(P_light - P) per point light, V = normalize(-P) for a local viewer
// (else +z), H = normalize(L + V), each with normalize_n (<= 1 LSB per component, math/normalize.hpp).
// Rounding: N.L and N.H are exact 2.28 dot products; d is rounded to 1.15; s comes from
// specular_lookup (error in specular.hpp); each term truncates < 2^-16 LSB.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/math/bits.hpp"
#include "q3d/math/clamp.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/shade/intensity.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"

// The per-pixel evaluation is forced inline into every kernel loop: with several call sites (the
// phong loop, segment ends, the partial segment) GCC otherwise keeps it out of line, which costs
// ~10 % more instructions per evaluated pixel (callgrind, docs/shading.md) and makes the cost of a
// kernel depend on how many other kernels the program instantiates.
#if defined(__GNUC__)
#define Q3D_SHADE_HOT [[gnu::always_inline]] inline
#else
#define Q3D_SHADE_HOT inline
#endif

namespace q3d::shade {

namespace detail {

// Round v >> s to nearest (s >= 0) without the overflow of v + half. 32-bit.
[[nodiscard]] constexpr std::int32_t shr_round32(std::int32_t v, int s) {
    return s <= 0 ? v : (v >> s) + ((v >> (s - 1)) & 1);
}

// The unit vector of an int32 vector of any magnitude: shifted so that its largest component fits
// normalize_n's 15-bit input (keeping as many bits as that allows), then normalised. The zero vector
// gives normal_default (+z). 32-bit. This is normalize_n(shr_round32(c, s)) with
// s = bit_length - 15, computed so that an interpolated normal costs no call and no CLZ (a Cortex-M0
// has none): such a normal (q2_14 << 16) with |N| >= 0.44 has its largest component >= |N| / sqrt 3
// >= 2^28, where bit_length32 is three comparisons, and its sum of squares is >= 2^28 after the
// shift, where rsqrt32's is too. The rounding shift ((v >> (s - 1)) + 1) >> 1 equals
// shr_round32(v, s) and cannot overflow (|v >> (s - 1)| < 2^16). normalize_n's clamp to +-32767
// only acts when rounding carries the largest component to 2^15, i.e. when m >> (s - 1) >= 65535
// (m, the OR of the |c|, bounds every |c| and rounding is monotone): only then is it applied.
[[nodiscard]] Q3D_SHADE_HOT vec3_n unit_of(std::int32_t x, std::int32_t y, std::int32_t z) {
    const std::uint32_t m = abs_u32(x) | abs_u32(y) | abs_u32(z);
    const int s = bit_length32(m) - 15;  // bit length above 15
    if (s > 0) {  // else |c| < 2^15 already: no shift, no clamp
        const int s1 = s - 1;
        x = ((x >> s1) + 1) >> 1;
        y = ((y >> s1) + 1) >> 1;
        z = ((z >> s1) + 1) >> 1;
        if ((m >> s1) >= 65535u) {  // a component may have rounded to +-2^15
            x = clamp_i32(x, -32767, 32767);
            y = clamp_i32(y, -32767, 32767);
            z = clamp_i32(z, -32767, 32767);
        }
    }
    return q3d::detail::normalize_n_unclamped(x, y, z);
}

// unit_of for the light, view and half vectors of point lights and a local viewer: one out-of-line
// copy (a call per vector), so that each feature set's kernels do not carry up to three inlined
// copies of the normalisation (m0bench_all_features' code: ./build.sh m0-bench, m0-sizes.md).
#if defined(__GNUC__)
[[gnu::noinline]]
#endif
[[nodiscard]] inline vec3_n unit_of_vector(std::int32_t x, std::int32_t y, std::int32_t z) {
    return unit_of(x, y, z);
}

// max(0, a.b) in 2^-20 units (0..2^20) for the specular lookup.
[[nodiscard]] constexpr std::uint32_t clamped_dot20(vec3_n a, vec3_n b) {
    const std::int32_t d = shr_round32(dot_raw32(a, b), 8);
    return static_cast<std::uint32_t>(clamp_i32(d, 0, 1 << 20));
}

// Forced inline: out of line, its vec3_n arguments go through memory (a memcpy each on the M0).
template <bool Specular, class Spec>
Q3D_SHADE_HOT constexpr void add_light(rgb_intensity& acc, const light_term& t, vec3_n n, vec3_n l, vec3_n h, const Spec& spec) {
    const std::int32_t ndl_raw = dot_raw32(n, l);
    const std::uint32_t d = saturate_unit15(shr_round32(ndl_raw, 13));
    acc.r += (t.kd[0] * d) >> 7;
    acc.g += (t.kd[1] * d) >> 7;
    acc.b += (t.kd[2] * d) >> 7;
    if constexpr (!Specular) {
        (void)h;
        (void)spec;
    } else {
        // Gate without a branch: lit is 0 or 1.
        const std::uint32_t lit = static_cast<std::uint32_t>(ndl_raw > 0);
        const std::uint32_t s = specular_lookup(spec, clamped_dot20(n, h)) * lit;
        acc.r += (t.ks[0] * s) >> 7;
        acc.g += (t.ks[1] * s) >> 7;
        acc.b += (t.ks[2] * s) >> 7;
    }
}

} // namespace detail

// Features: the feature_* bits of light.hpp; bits not set cost nothing (the code is not there).
// Spec: specular_table, or no_specular when Features lacks feature_specular (then no pow code and no
// table type appear in the program: what lets a Gouraud-only firmware link no Phong code).
template <unsigned Features, int MaxLights, class Spec>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_at(const lighting<MaxLights>& lt, const Spec& spec, vec3_n n,
                                            const std::int32_t* p) {
    static_assert((Features & feature_specular) == 0 || std::is_same_v<Spec, specular_table>,
                  "specular kernels need the t^n table");
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    rgb_intensity acc{lt.ambient[0], lt.ambient[1], lt.ambient[2]};
    vec3_n v = normal_default;  // towards the viewer: +z at infinity
    if constexpr (local_viewer) v = detail::unit_of_vector(-p[0], -p[1], -p[2]);
    if constexpr ((Features & feature_two_sided) != 0) {
        const std::int16_t sign = dot_raw32(n, v) < 0 ? -1 : 1;  // seen from the back: light the back
        n = {q2_14::from_raw(static_cast<std::int16_t>(n.x.raw() * sign)),
             q2_14::from_raw(static_cast<std::int16_t>(n.y.raw() * sign)),
             q2_14::from_raw(static_cast<std::int16_t>(n.z.raw() * sign))};
    }
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        vec3_n h = t.h;
        if constexpr (specular && local_viewer)
            h = detail::unit_of_vector(std::int32_t(t.l.x.raw()) + v.x.raw(), std::int32_t(t.l.y.raw()) + v.y.raw(),
                                std::int32_t(t.l.z.raw()) + v.z.raw());
        detail::add_light<specular>(acc, t, n, t.l, h, spec);
    }
    if constexpr ((Features & feature_point_lights) != 0) {
        // |t.p| <= 2^30 (setup), but a vertex far from the eye saturates p at +-(2^31 - 1), where
        // t.p - p would overflow: then both are halved (no UB; the direction is all unit_of keeps).
        const int far = ((abs_u32(p[0]) | abs_u32(p[1]) | abs_u32(p[2])) >> 30) != 0 ? 1 : 0;
        for (int i = 0; i < lt.point_count; ++i) {
            const light_term& t = lt.point[i];
            const vec3_n l = detail::unit_of_vector((t.p[0] >> far) - (p[0] >> far), (t.p[1] >> far) - (p[1] >> far),
                                             (t.p[2] >> far) - (p[2] >> far));
            vec3_n h{};
            if constexpr (specular)
                h = detail::unit_of_vector(std::int32_t(l.x.raw()) + v.x.raw(), std::int32_t(l.y.raw()) + v.y.raw(),
                                    std::int32_t(l.z.raw()) + v.z.raw());
            detail::add_light<specular>(acc, t, n, l, h, spec);
        }
    }
    (void)p;
    acc.r = saturate_intensity(acc.r);
    acc.g = saturate_intensity(acc.g);
    acc.b = saturate_intensity(acc.b);
    return acc;
}

} // namespace q3d::shade
