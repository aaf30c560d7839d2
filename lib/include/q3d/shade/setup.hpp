// q3d/shade/setup.hpp - once per draw: lights and material folded into the constants a kernel reads.
//
// prepare() turns a light_set + material into `lighting`: per light and channel the products
// Md*C and Ms*C as 8.8 (<= 65280, rounded to nearest), the ambient term as 8.16, unit light vectors
// and, for directional lights with a viewer at infinity, the constant half vector H, all q2_14 rounded
// to nearest. Directional and point lights go to separate lists so that kernels loop over each list
// without a per-pixel branch on the light kind. 64-bit arithmetic and divisions: per-draw setup only.
//
// Point-light positions are converted to the kernels' position units, 2^-(position_frac_bits + 8)
// (see varyings.hpp), and must lie within 2^30 of those units of the eye (2^10 object units at the
// default 12 fraction bits).
#pragma once
#include <cstdint>

#include "q3d/math/isqrt.hpp"
#include "q3d/normal.hpp"
#include "q3d/shade/light.hpp"
#include "q3d/status.hpp"

namespace q3d::shade {

// Fraction bits of the view-space position varyings (vertex.hpp). The draw's shade_transform holds
// the value a scene uses; lighting's copy records what prepare() converted point lights with, and
// every draw checks that they agree (draw_checks.hpp).
inline constexpr int default_position_frac_bits = 12;

struct light_term {
    vec3_n l{};               // directional: unit vector towards the light
    vec3_n h{};               // directional with a viewer at infinity: the unit half vector
    std::int32_t p[3]{};      // point: position in position-varying units
    std::uint32_t kd[3]{};    // Md*C per channel, 8.8
    std::uint32_t ks[3]{};    // Ms*C per channel, 8.8
};

template <int MaxLights = default_max_lights>
struct lighting {
    std::uint32_t ambient[3]{};  // Ma*A per channel, 8.16
    light_term dir[MaxLights]{};
    light_term point[MaxLights]{};
    int dir_count = 0, point_count = 0;
    int shininess = 1;
    bool local_viewer = false;
    int position_frac_bits = default_position_frac_bits;
    unsigned features = 0;   // feature_* bits this lighting needs (light.hpp)
    // Sums over lights of the largest channel product (8.8), for the adaptive-k error bound.
    std::uint32_t kd_max_sum = 0, ks_max_sum = 0;
};

namespace detail {

// Round-to-nearest unit vector of a non-zero 64-bit vector, q2_14. False for the zero vector.
[[nodiscard]] constexpr bool unit_q2_14(std::int64_t x, std::int64_t y, std::int64_t z, vec3_n& out) {
    // Bring the largest component to about 2^30 so the squares fit in 64 bits and keep precision.
    std::int64_t m = x < 0 ? -x : x;
    const std::int64_t ay = y < 0 ? -y : y, az = z < 0 ? -z : z;
    m = m > ay ? m : ay;
    m = m > az ? m : az;
    if (m == 0) return false;
    while (m >= (std::int64_t(1) << 31)) { x /= 2; y /= 2; z /= 2; m /= 2; }
    while (m < (std::int64_t(1) << 29)) { x *= 2; y *= 2; z *= 2; m *= 2; }
    const std::uint64_t len2 = std::uint64_t(x * x) + std::uint64_t(y * y) + std::uint64_t(z * z);
    const std::int64_t len = std::int64_t(isqrt64(len2));  // >= 2^29, within 1 of the true length
    auto comp = [len](std::int64_t c) {
        const std::int64_t s = c * 16384;
        const std::int64_t r = s >= 0 ? (s + len / 2) / len : -((-s + len / 2) / len);
        return q2_14::from_raw(static_cast<std::int16_t>(r > 16384 ? 16384 : (r < -16384 ? -16384 : r)));
    };
    out = {comp(x), comp(y), comp(z)};
    return true;
}

// c1 * c2 / 255 in 8.8, rounded to nearest: <= 65280.
[[nodiscard]] constexpr std::uint32_t product_8_8(unsigned c1, unsigned c2) {
    return (c1 * c2 * 256u + 127u) / 255u;
}

} // namespace detail

// Fold lights and material into `out`. status::bad_argument for a shininess outside
// 1..max_shininess, a light count outside 0..MaxLights, a zero directional vector or a point light
// whose position does not fit the position varying's units; position_frac_bits must be 0..14.
template <int MaxLights>
[[nodiscard]] constexpr status prepare(const light_set<MaxLights>& ls, const material& m,
                                       int position_frac_bits, lighting<MaxLights>& out) {
    if (m.shininess < 1 || m.shininess > max_shininess) return status::bad_argument;
    if (ls.count < 0 || ls.count > MaxLights) return status::bad_argument;
    if (position_frac_bits < 0 || position_frac_bits > 14) return status::bad_argument;
    lighting<MaxLights> r{};
    r.shininess = m.shininess;
    r.local_viewer = ls.viewer == viewer_kind::local;
    r.position_frac_bits = position_frac_bits;
    const unsigned ma[3] = {m.ambient.r, m.ambient.g, m.ambient.b};
    const unsigned md[3] = {m.diffuse.r, m.diffuse.g, m.diffuse.b};
    const unsigned ms[3] = {m.specular.r, m.specular.g, m.specular.b};
    const unsigned la[3] = {ls.ambient.r, ls.ambient.g, ls.ambient.b};
    for (int c = 0; c < 3; ++c) r.ambient[c] = (ma[c] * la[c] * 65536u + 127u) / 255u;
    bool any_specular = false;
    for (int i = 0; i < ls.count; ++i) {
        const light& src = ls.lights[i];
        light_term t{};
        const unsigned lc[3] = {src.color.r, src.color.g, src.color.b};
        std::uint32_t kd_max = 0, ks_max = 0;
        for (int c = 0; c < 3; ++c) {
            t.kd[c] = detail::product_8_8(md[c], lc[c]);
            t.ks[c] = detail::product_8_8(ms[c], lc[c]);
            kd_max = t.kd[c] > kd_max ? t.kd[c] : kd_max;
            ks_max = t.ks[c] > ks_max ? t.ks[c] : ks_max;
        }
        any_specular = any_specular || ks_max != 0;
        r.kd_max_sum += kd_max;
        r.ks_max_sum += ks_max;
        if (src.kind == light_kind::directional) {
            if (!detail::unit_q2_14(src.vector.x.raw(), src.vector.y.raw(), src.vector.z.raw(), t.l))
                return status::bad_argument;
            // H = normalize(L + V) with V = +z. L = -V has no half vector; +z stands in for it, as
            // normalize_n does for a zero vector (the reference does the same).
            const std::int64_t hx = t.l.x.raw(), hy = t.l.y.raw(), hz = std::int64_t(t.l.z.raw()) + 16384;
            if (!detail::unit_q2_14(hx, hy, hz, t.h)) t.h = normal_default;
            r.dir[r.dir_count++] = t;
        } else {
            const std::int64_t v[3] = {src.vector.x.raw(), src.vector.y.raw(), src.vector.z.raw()};
            for (int c = 0; c < 3; ++c) {
                // q16_16 -> 2^-(F + 8) units, the units of the kernels' positions (varyings.hpp).
                const std::int64_t p = q3d::detail::shr_round(v[c], 16 - (position_frac_bits + 8));
                if (p > (std::int64_t(1) << 30) || p < -(std::int64_t(1) << 30)) return status::bad_argument;
                t.p[c] = static_cast<std::int32_t>(p);
            }
            r.point[r.point_count++] = t;
        }
    }
    r.features = (any_specular ? feature_specular : 0u) | (r.point_count > 0 ? feature_point_lights : 0u) |
                 (r.local_viewer ? feature_local_viewer : 0u) | (ls.two_sided ? feature_two_sided : 0u);
    out = r;
    return status::ok;
}

} // namespace q3d::shade
