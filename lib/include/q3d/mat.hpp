// q3d/mat.hpp - 3x3 and 4x4 matrices of q16_16.
//
// Row-major storage, column vectors: p' = M * p, and (A * B) * p = A * (B * p), so a model-view matrix
// is view * model. Each output element is an exact 64-bit sum of products rounded once to nearest
// (ties toward +infinity) and wrapped to 32 bits (the sum is formed modulo 2^64: no UB).
// Cost: 64-bit multiplies; per-vertex and per-draw work only, never per pixel.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/vec.hpp"

namespace q3d {

struct mat3 {
    q16_16 m[3][3];
};

struct mat4 {
    q16_16 m[4][4];
};

namespace detail {
// A 64-bit sum of products formed modulo 2^64 (exact unless the raws are near +-2^31: four products
// of 2^62 overflow int64), rounded once to q16_16 and wrapped.
constexpr q16_16 round_sum_16(std::uint64_t s) {
    return q16_16::from_raw(wrap_to<std::int32_t>(shr_round(wrap_to<std::int64_t>(s), 16)));
}
constexpr std::uint64_t mul_u64(q16_16 a, q16_16 b) {
    return static_cast<std::uint64_t>(std::int64_t(a.raw()) * b.raw());
}
} // namespace detail

[[nodiscard]] constexpr mat4 identity4() {
    mat4 r{};
    for (int i = 0; i < 4; ++i) r.m[i][i] = q16_16::one();
    return r;
}

[[nodiscard]] constexpr mat3 identity3() {
    mat3 r{};
    for (int i = 0; i < 3; ++i) r.m[i][i] = q16_16::one();
    return r;
}

[[nodiscard]] constexpr mat4 operator*(const mat4& a, const mat4& b) {
    mat4 r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            std::uint64_t s = 0;
            for (int k = 0; k < 4; ++k) s += detail::mul_u64(a.m[i][k], b.m[k][j]);
            r.m[i][j] = detail::round_sum_16(s);
        }
    return r;
}

[[nodiscard]] constexpr mat3 operator*(const mat3& a, const mat3& b) {
    mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            std::uint64_t s = 0;
            for (int k = 0; k < 3; ++k) s += detail::mul_u64(a.m[i][k], b.m[k][j]);
            r.m[i][j] = detail::round_sum_16(s);
        }
    return r;
}

[[nodiscard]] constexpr vec4_16 operator*(const mat4& a, vec4_16 v) {
    const q16_16 in[4] = {v.x, v.y, v.z, v.w};
    q16_16 out[4]{};
    for (int i = 0; i < 4; ++i) {
        std::uint64_t s = 0;
        for (int k = 0; k < 4; ++k) s += detail::mul_u64(a.m[i][k], in[k]);
        out[i] = detail::round_sum_16(s);
    }
    return {out[0], out[1], out[2], out[3]};
}

[[nodiscard]] constexpr vec3_16 operator*(const mat3& a, vec3_16 v) {
    const q16_16 in[3] = {v.x, v.y, v.z};
    q16_16 out[3]{};
    for (int i = 0; i < 3; ++i) {
        std::uint64_t s = 0;
        for (int k = 0; k < 3; ++k) s += detail::mul_u64(a.m[i][k], in[k]);
        out[i] = detail::round_sum_16(s);
    }
    return {out[0], out[1], out[2]};
}

// The upper-left 3x3 block (the linear part of an affine transform).
[[nodiscard]] constexpr mat3 linear_part(const mat4& a) {
    mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j];
    return r;
}

} // namespace q3d
