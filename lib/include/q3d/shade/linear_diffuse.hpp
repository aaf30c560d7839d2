// q3d/shade/linear_diffuse.hpp - the diffuse sum of several directional lights as one 3x3 product,
// for the adaptive kernel's triangles that every light lights all over (adaptive_shader.hpp).
//
// Where N.L > 0 for every light, sum_i kd_ci max(0, N.L_i) = sum_i kd_ci N.L_i = M_c . N with the
// per-draw matrix M_cj = sum_i kd_ci L_ij: 9 products a pixel for any number of lights, against the
// per-light form's 6 a light (add_light in evaluate.hpp: N.L and three kd * d). It pays from two
// lights; the specular terms stay per light (their gate is open: N.L > 0).
//
// Formats: M''_cj = round(M_cj / 2^16) (kd 8.8 raws, L q2_14 raws), int32; the diffuse term of
// channel c in 8.16 is max(0, (M''_c . N + 8) >> 4), N the q2_14 unit normal as int32. Overflow:
// |M''_c| <= sum_i kd_ci |L_i| / 2^16 + 1 <= sum_i kd_ci (1 + 2^-13) / 4 + 1 (|L_i| <= 16384 + 1, the
// rounded unit vector) and |N| <= 16384 (1 + 2^-13), so |M''_c . N| and every partial sum
// (Cauchy-Schwarz) stay below 2^31 - 2^21 when sum_i kd_ci <= 2^19 - 2^10 for every channel
// (linear_diffuse_fits; else the kernel is not used).
// Error against the per-light form (light_sum_px), 2^-16 LSB units, per channel:
//   per light: its d rounded to 1.15 (kd / 256), its truncating shift (1), and its clamp of d at
//     32768 where N.L exceeds 1 by the roundings of N and L (< 2^-12: kd / 16);
//   the matrix: its entries rounded (0.5 |N|_1 / 16 < 888) and the final shift (0.5).
// linear_diffuse_error16 sums these per channel (each division's floor + 1);
// linear_diffuse_error_q8 is the largest channel's in 2^-8 LSB (the adaptive budget's units), rounded
// up. Measured against both: tests/shade/test_linear_diffuse.cpp.
#pragma once
#include <cstdint>

#include "q3d/shade/evaluate.hpp"

namespace q3d::shade {

template <int MaxLights>
struct linear_lighting {
    pixel_lighting<MaxLights> px;  // start, the lights' H and ks for the specular terms, the table
    std::int32_t m[3][3]{};        // M''_cj
};

// Whether the 3x3 form fits 32 bits for this lighting (see above).
template <int MaxLights>
[[nodiscard]] constexpr bool linear_diffuse_fits(const lighting<MaxLights>& lt) {
    for (int c = 0; c < 3; ++c) {
        std::uint32_t sum = 0;
        for (int i = 0; i < lt.dir_count; ++i) sum += lt.dir[i].kd[c];
        if (sum > (1u << 19) - (1u << 10)) return false;
    }
    return true;
}

template <int MaxLights>
[[nodiscard]] constexpr linear_lighting<MaxLights> linear_lighting_of(const lighting<MaxLights>& lt,
                                                                      const specular_table& spec, std::uint32_t bias) {
    linear_lighting<MaxLights> r{};
    r.px = pixel_lighting_of(lt, spec, bias);
    for (int c = 0; c < 3; ++c)
        for (int j = 0; j < 3; ++j) {
            std::int64_t sum = 0;  // |.| <= 16 * 65280 * 16384 < 2^35
            for (int i = 0; i < lt.dir_count; ++i) {
                const vec3_n& l = lt.dir[i].l;
                const std::int32_t lj = j == 0 ? l.x.raw() : (j == 1 ? l.y.raw() : l.z.raw());
                sum += std::int64_t(lt.dir[i].kd[c]) * lj;
            }
            r.m[c][j] = static_cast<std::int32_t>(q3d::detail::shr_round(sum, 16));
        }
    return r;
}

// The bound above for channel c, 2^-16 LSB: per light kd / 256 + kd / 16 + 1, each division rounded
// up (+ 2), and the matrix's 889.
template <int MaxLights>
[[nodiscard]] constexpr std::uint32_t linear_diffuse_error16(const lighting<MaxLights>& lt, int c) {
    std::uint32_t e = 889;
    for (int i = 0; i < lt.dir_count; ++i) e += lt.dir[i].kd[c] / 256 + lt.dir[i].kd[c] / 16 + 3;
    return e;
}

// The largest channel's bound in 2^-8 LSB, rounded up.
template <int MaxLights>
[[nodiscard]] constexpr std::uint32_t linear_diffuse_error_q8(const lighting<MaxLights>& lt) {
    std::uint32_t worst = 0;
    for (int c = 0; c < 3; ++c) {
        const std::uint32_t e = linear_diffuse_error16(lt, c);
        worst = e > worst ? e : worst;
    }
    return (worst + 255) / 256;
}

// Whether every directional light lights every covered pixel of the triangle whose rasterized vertex
// normals (q2_14 raws) are n[0..2] past the specular gate's ramp: N.L >= lit_margin = 2^24 + 2^18
// (1/16 + 2^-10 of 2^28) at each vertex. A pixel's interpolated normal N is a convex combination of
// those, so N.L >= lit_margin too, up to the planes' error: below 0.1 raw units per component
// (plane32.hpp: 1.126 + 0.626 d units of 2^-16, d < 2^13 pixels), 0.17 in length, which turns N by
// at most 0.17 / |N| rad (|N| in raw units). The unit normal's N.L is then at least
// lit_margin / (2^14 |N|) - 0.17 / |N| >= 1/16 + 2^-10 - 2^-16.6 (|L| = 2^14, |N| <= 16386; a shorter
// N only raises it), and unit_of's rounding and normalize_n's lower it by at most 2^-12.6 more, so
// the rounded d = N.L in 1.15 stays >= 2^11 + 22: the max(0, .) never acts and the gate is open
// (gated_specular). tests/shade/test_linear_diffuse.cpp checks it at the margin with short normals.
inline constexpr std::int32_t linear_lit_margin = (1 << 24) + (1 << 18);

template <int MaxLights>
[[nodiscard]] constexpr bool lit_everywhere(const lighting<MaxLights>& lt, const std::int32_t (*n)[3]) {
    for (int i = 0; i < lt.dir_count; ++i) {
        const vec3_n& l = lt.dir[i].l;
        for (int j = 0; j < 3; ++j)
            if (l.x.raw() * n[j][0] + l.y.raw() * n[j][1] + l.z.raw() * n[j][2] < linear_lit_margin) return false;
    }
    return true;
}

// light_sum_px's value with the diffuse terms from the matrix, for a normal where every light is lit
// (lit_everywhere): within linear_diffuse_error_q8 of it per channel. Per pixel: 9 products, then per
// light N.H, the table and three ks products.
template <unsigned Features, int MaxLights>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_sum_linear(const linear_lighting<MaxLights>& ll,
                                                          q3d::detail::unit_i32 n) {
    static_assert(!needs_position(Features), "the 3x3 form is for directional lights and a viewer at infinity");
    if constexpr ((Features & feature_two_sided) != 0) n = detail::facing(n, n.z);  // V = +z
    const pixel_lighting<MaxLights>& pl = ll.px;
    auto diffuse = [&n](const std::int32_t* m) {
        const std::int32_t d = (m[0] * n.x + m[1] * n.y + m[2] * n.z + 8) >> 4;  // arithmetic shift
        return d < 0 ? 0u : static_cast<std::uint32_t>(d);
    };
    rgb_intensity acc{pl.start[0] + diffuse(ll.m[0]), pl.start[1] + diffuse(ll.m[1]), pl.start[2] + diffuse(ll.m[2])};
    if constexpr ((Features & feature_specular) != 0) {
        const int count = pl.dir_count < MaxLights ? pl.dir_count : MaxLights;
        for (int i = 0; i < count; ++i)  // add_light's specular term, its gate open (lit_everywhere)
            detail::add_specular(acc, detail::half_dot_t20(n, pl.dir[i].h, pl.spec.near), pl.dir[i].ks, pl.spec);
    }
    return acc;
}

} // namespace q3d::shade
