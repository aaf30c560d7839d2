// q3d/shade/evaluate.hpp - the lighting formula of light.hpp at one point. PER-PIXEL code: 32-bit
// operations only (16x16->32 and 32x32->32 multiplies, no division, no 64-bit).
//
// light_at<Features>(lt, spec, n, p) with
//   n     the unit normal, q2_14 (normalize_n of the interpolated normal);
//   p     the view-space position in 2^-(position_frac_bits + 8) units (read only with point lights
//         or a local viewer; see varyings.hpp);
//   spec  the t^n table of the material's shininess (read only with feature_specular).
// Per light: d = max(0, N.L) and s = g(N.L) max(0, N.H)^n with the gate g = clamp(16 N.L, 0, 1), then
//   I_c += (kd_c * d) >> 7 + (ks_c * s) >> 7          (kd, ks 8.8; d, s 1.15; I 8.16)
// so each term is at most 2^24 and the sum of ambient plus 2 * 16 lights stays below 2^30: the
// saturation at the end never sees a wrapped value. The gate (no highlight on the unlit side) opens
// over 0 < N.L < 1/16 rather than at once (gated_specular says why), as in the reference.
// Local vectors: L = normalize(P_light - P) per point light, V = normalize(-P) for a local viewer
// (else +z), H = normalize(L + V), each with normalize_n (<= 1 LSB per component, math/normalize.hpp).
// Rounding: N.L and N.H are exact 2.28 dot products; d is rounded to 1.15; s comes from
// specular_lookup (error in specular.hpp); each term truncates < 2^-16 LSB.
// The kernels' exact evaluations (smooth.hpp exact_light) read directional lights with a viewer at
// infinity through pixel_lighting, prepared once per draw, and light_sum_px: the same arithmetic in
// the same order on 32-bit words (tests/shade: ShadeLighting.PixelLightingMatchesLightAt).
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

using q3d::detail::unit_i32;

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
// unit_of_i32 gives the components as int32 (the per-pixel form), unit_of as q2_14; fit15 the
// shifted vector before normalize_n (|c| <= 32767: what the rows pass stores, rows.hpp).
[[nodiscard]] Q3D_SHADE_HOT unit_i32 fit15(std::int32_t x, std::int32_t y, std::int32_t z) {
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
    return {x, y, z};
}

[[nodiscard]] Q3D_SHADE_HOT unit_i32 unit_of_i32(std::int32_t x, std::int32_t y, std::int32_t z) {
    const unit_i32 f = fit15(x, y, z);
    return q3d::detail::normalize_n_i32(f.x, f.y, f.z);
}

[[nodiscard]] Q3D_SHADE_HOT vec3_n unit_of(std::int32_t x, std::int32_t y, std::int32_t z) {
    return q3d::detail::to_vec3_n(unit_of_i32(x, y, z));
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

[[nodiscard]] constexpr unit_i32 widen(vec3_n v) { return {v.x.raw(), v.y.raw(), v.z.raw()}; }

[[nodiscard]] constexpr std::int32_t dot_i32(unit_i32 a, unit_i32 b) {  // exact: |.| <= 3 * 2^28
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// N.H of the unit normal n and the unit half vector h (q2_14 raws) in 2^-20 units, for
// specular_lookup. Away from the highlight it is the exact 2.28 dot product rounded. From t >= near
// on (specular_reader::near: 1 - t < 16 / n for n >= 128, where t^n's slope n t^(n-1) amplifies any
// error of t) it is 1 - |n - h|^2 / 2 instead: for unit vectors the two are equal, but n and h are
// each within 1 LSB of unit length and the dot product carries their length errors a + b into t
// whole, which at n = 1024 is ~8 LSB of a channel, while in |n - h|^2 / 2 they cancel to first
// order and only the direction errors e remain, weighted by |n - h| (t' - t = (n - h).e + |e|^2 / 2):
// the smaller the closer to the peak, where the slope is largest. Exact integer arithmetic: |n - h|
// <= 0.5 there (|n - h|^2 = 2 - 2 t, 1 - t <= 1/8), each component below 2^13 raw, the sum of squares
// below 2^28; rounded to 2^-20 (half up). At the switch both forms are within their error of N.H,
// so the step between them is within that too.
// Cost: one compare away from the highlight; 3 subtractions, 3 products and 4 operations near it.
[[nodiscard]] Q3D_SHADE_HOT constexpr std::int32_t half_dot_t20(unit_i32 n, unit_i32 h, std::int32_t near) {
    const std::int32_t t = (dot_i32(n, h) + 128) >> 8;
    if (t < near) return t;
    const std::int32_t dx = n.x - h.x, dy = n.y - h.y, dz = n.z - h.z;
    return (1 << 20) - ((dx * dx + dy * dy + dz * dz + 256) >> 9);  // |n - h|^2 / 2 in 2^-29
}

// The specular gate: no highlight on the unlit side (N.L <= 0), opened gradually over
// 0 < N.L < 1/16 (s times 16 N.L) instead of at once. A step at N.L = 0 would jump by ks t^n,
// up to 64 LSB at n = 1 where t can still be 0.7 at the terminator, wherever the fixed-point N.L and
// the exact one disagree in sign (a band of ~1e-4 in N.L); the ramp's slope turns that disagreement
// into < 0.4 LSB (16 ks t^n 1e-4). d is the rounded N.L in 1.15 (add_light's), the product
// s * d < 2^15 * 2^11 fits, truncated (< 2^-15 of s).
[[nodiscard]] Q3D_SHADE_HOT constexpr std::uint32_t gated_specular(std::uint32_t s, std::uint32_t d15) {
    return d15 < specular_ramp_d15 ? (s * d15) >> specular_ramp_shift : s;
}

// The specular term ks * s of one light added to acc, s = specular_lookup_signed(spec, t) with t =
// half_dot_t20 (add_light's, gated by its d; light_sum_linear's, whose gate is open).
template <class Spec>
Q3D_SHADE_HOT constexpr void add_specular(rgb_intensity& acc, std::int32_t t, const std::uint32_t* ks, const Spec& spec,
                                          std::uint32_t d15 = specular_ramp_d15) {
    const std::uint32_t s = gated_specular(specular_lookup_signed(spec, t), d15);
    acc.r += (ks[0] * s) >> 7;
    acc.g += (ks[1] * s) >> 7;
    acc.b += (ks[2] * s) >> 7;
}

// kd d and ks s added to acc, s = t^n from the table, ramped by gated_specular where `ramp`.
template <bool Specular, class Spec>
Q3D_SHADE_HOT constexpr void add_terms(rgb_intensity& acc, std::uint32_t d, std::int32_t t, const std::uint32_t* kd,
                                       const std::uint32_t* ks, const Spec& spec, bool ramp) {
    acc.r += (kd[0] * d) >> 7;
    acc.g += (kd[1] * d) >> 7;
    acc.b += (kd[2] * d) >> 7;
    if constexpr (Specular) {
        if (ramp) add_specular(acc, t, ks, spec, d);
        else add_specular(acc, t, ks, spec);
    } else {
        (void)t;
        (void)ks;
        (void)spec;
        (void)ramp;
    }
}

// One light's terms added to acc (forced inline: out of line its vectors go through memory, a memcpy
// each on the M0). Where the rounded d = max(0, round(N.L)) is 0 nothing is added (the gate's ramp is
// 0 there too), so the light is skipped. Else d = min(32768, round(N.L / 2^13)) (1.15; the
// rounding shift is (v + 2^12) >> 13 = shr_round32(v, 13), no overflow for |v| <= 3 * 2^28) and
// t = half_dot_t20(n, h) in 2^-20 units for specular_lookup (read as max(0, t), saturated at 2^20),
// its term ramped in by gated_specular while d < 1/16. Both products come first, so the normal is
// dead before the sums are touched (fewer live registers).
template <bool Specular, class Spec>
Q3D_SHADE_HOT constexpr void add_light(rgb_intensity& acc, unit_i32 n, unit_i32 l, unit_i32 h, const std::uint32_t* kd,
                                       const std::uint32_t* ks, const Spec& spec) {
    const std::int32_t ndl = dot_i32(n, l);
    std::int32_t t = 0;
    if constexpr (Specular) t = half_dot_t20(n, h, spec.near);
    const std::int32_t u = ndl + 4096;  // d = u >> 13
    if (u < std::int32_t(specular_ramp_d15 << 13)) {  // d < 1/16: unlit, or inside the gate's ramp
        if (u < 8192) return;                          // d = 0: nothing to add
        add_terms<Specular>(acc, static_cast<std::uint32_t>(u) >> 13, t, kd, ks, spec, true);
        return;
    }
    std::uint32_t d = static_cast<std::uint32_t>(u) >> 13;
    if ((d >> 15) != 0) d = 32768u;  // d >= 32768: min(32768, d)
    add_terms<Specular>(acc, d, t, kd, ks, spec, false);
    (void)h;
}

template <unsigned Features>
[[nodiscard]] constexpr auto reader_for(const specular_table& spec) {
    if constexpr ((Features & feature_specular) != 0) return reader_of(spec);
    else return no_specular{};
}
template <unsigned Features>
[[nodiscard]] constexpr no_specular reader_for(const no_specular& s) {
    return s;
}

// Two-sided lighting: n negated where it points away from the viewer v (dot < 0).
[[nodiscard]] constexpr unit_i32 facing(unit_i32 n, std::int32_t n_dot_v) {
    return n_dot_v < 0 ? unit_i32{-n.x, -n.y, -n.z} : n;
}

} // namespace detail

// What the per-pixel evaluation of directional lights with a viewer at infinity reads, laid out once
// per draw by the kernels' constructors (pixel_lighting_of): the vectors widened to int32 and every
// field a 32-bit word at a small offset from one base, so a Cortex-M0 reaches each with one LDR (an
// int16 needs two: LDRSH has no immediate offset), and the table's shift, mask and rounding half
// computed once. `start` is the ambient term plus a bias: 0 for light_varyings, 2^15 for phong's
// packing (pack_biased in intensity.hpp). Values are those of light_at, bit for bit.
struct light_px {
    q3d::detail::unit_i32 l, h;   // unit vector towards the light, unit half vector (q2_14 raws)
    std::uint32_t kd[3], ks[3];  // 8.8
};

template <int MaxLights>
struct pixel_lighting {
    std::uint32_t start[3]{};  // 8.16: ambient + bias
    int dir_count = 0;
    specular_reader spec{};
    light_px dir[MaxLights]{};
};

template <int MaxLights>
[[nodiscard]] constexpr pixel_lighting<MaxLights> pixel_lighting_of(const lighting<MaxLights>& lt,
                                                                    const specular_table& spec, std::uint32_t bias) {
    pixel_lighting<MaxLights> r{};
    for (int c = 0; c < 3; ++c) r.start[c] = lt.ambient[c] + bias;
    r.dir_count = lt.dir_count;
    r.spec = reader_of(spec);
    for (int i = 0; i < lt.dir_count; ++i) {
        r.dir[i].l = detail::widen(lt.dir[i].l);
        r.dir[i].h = detail::widen(lt.dir[i].h);
        for (int c = 0; c < 3; ++c) {
            r.dir[i].kd[c] = lt.dir[i].kd[c];
            r.dir[i].ks[c] = lt.dir[i].ks[c];
        }
    }
    return r;
}

// light_at's sum for directional lights and a viewer at infinity, from pixel_lighting and the int32
// unit normal, before saturation: start + the lights' terms (< 2^30, see above).
template <unsigned Features, int MaxLights>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_sum_px(const pixel_lighting<MaxLights>& pl, q3d::detail::unit_i32 n) {
    static_assert(!needs_position(Features), "pixel_lighting is for directional lights and a viewer at infinity");
    constexpr bool specular = (Features & feature_specular) != 0;
    if constexpr ((Features & feature_two_sided) != 0) n = detail::facing(n, n.z);  // V = +z
    rgb_intensity acc{pl.start[0], pl.start[1], pl.start[2]};
    // dir_count <= MaxLights (prepare): said here so that a one-light kernel has no loop.
    const int count = pl.dir_count < MaxLights ? pl.dir_count : MaxLights;
    for (int i = 0; i < count; ++i) {
        const light_px& t = pl.dir[i];
        detail::add_light<specular>(acc, n, t.l, t.h, t.kd, t.ks, pl.spec);
    }
    return acc;
}

[[nodiscard]] constexpr rgb_intensity saturated(rgb_intensity acc) {
    return {saturate_intensity(acc.r), saturate_intensity(acc.g), saturate_intensity(acc.b)};
}

// Features: the feature_* bits of light.hpp; bits not set cost nothing (the code is not there).
// Spec: specular_table, or no_specular when Features lacks feature_specular (then no pow code and no
// table type appear in the program: what lets a Gouraud-only firmware link no Phong code).
template <unsigned Features, int MaxLights, class Spec>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_at(const lighting<MaxLights>& lt, const Spec& spec, vec3_n n_in,
                                                   const std::int32_t* p) {
    static_assert((Features & feature_specular) == 0 || std::is_same_v<Spec, specular_table>,
                  "specular kernels need the t^n table");
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    const auto rd = detail::reader_for<Features>(spec);
    detail::unit_i32 n = detail::widen(n_in);
    rgb_intensity acc{lt.ambient[0], lt.ambient[1], lt.ambient[2]};
    vec3_n v = normal_default;  // towards the viewer: +z at infinity
    if constexpr (local_viewer) v = detail::unit_of_vector(-p[0], -p[1], -p[2]);
    if constexpr ((Features & feature_two_sided) != 0) n = detail::facing(n, detail::dot_i32(n, detail::widen(v)));
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        vec3_n h = t.h;
        if constexpr (specular && local_viewer)
            h = detail::unit_of_vector(std::int32_t(t.l.x.raw()) + v.x.raw(), std::int32_t(t.l.y.raw()) + v.y.raw(),
                                       std::int32_t(t.l.z.raw()) + v.z.raw());
        detail::add_light<specular>(acc, n, detail::widen(t.l), detail::widen(h), t.kd, t.ks, rd);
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
            detail::add_light<specular>(acc, n, detail::widen(l), detail::widen(h), t.kd, t.ks, rd);
        }
    }
    (void)p;
    return saturated(acc);
}

} // namespace q3d::shade
