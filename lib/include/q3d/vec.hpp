// q3d/vec.hpp - 3- and 4-component vectors of Q values.
//
// vec3<T> / vec4<T> are plain aggregates of a q<I, F> type. Component-wise + and - wrap like the scalar
// operators. dot() and cross() accumulate exact products in 64 bits and round once at the end (to
// nearest, ties toward +infinity), so a dot of unit q2_14 vectors is exact before that rounding.
// Those 64-bit sums are formed modulo 2^64: exact unless 32-bit raws near +-2^31 push them past
// int64, where they wrap (no undefined behaviour anywhere).
// Cost: dot/cross of 32-bit formats use 64-bit products (per-vertex work); dot_raw32 of 16-bit formats
// needs only 16x16->32 multiplies (per-pixel work).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"

namespace q3d {

template <class T>
struct vec3 {
    T x, y, z;
    friend constexpr vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend constexpr vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend constexpr vec3 operator-(vec3 a) { return {-a.x, -a.y, -a.z}; }
    friend constexpr bool operator==(vec3 a, vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
    friend constexpr bool operator!=(vec3 a, vec3 b) { return !(a == b); }
};

template <class T>
struct vec4 {
    T x, y, z, w;
    friend constexpr bool operator==(vec4 a, vec4 b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }
    friend constexpr bool operator!=(vec4 a, vec4 b) { return !(a == b); }
};

using vec3_16 = vec3<q16_16>;
using vec3_n = vec3<q2_14>;  // unit vectors and normals
using vec4_16 = vec4<q16_16>;

namespace detail {
// Products of raws as 64-bit patterns, summed modulo 2^64: exact whenever the true sum fits int64
// (always, unless 32-bit raws are near +-2^31), wrapped otherwise, never undefined.
constexpr std::uint64_t prod_u64(std::int64_t a, std::int64_t b) { return static_cast<std::uint64_t>(a * b); }
constexpr std::int64_t sum_wrap(std::uint64_t s) { return wrap_to<std::int64_t>(s); }
} // namespace detail

// Exact sum of products, 2F fraction bits, in 64 bits (no rounding); wraps modulo 2^64 only when
// the sum exceeds int64 (components near +-2^31 raw).
template <int I, int F>
[[nodiscard]] constexpr std::int64_t dot_exact(vec3<q<I, F>> a, vec3<q<I, F>> b) {
    return detail::sum_wrap(detail::prod_u64(a.x.raw(), b.x.raw()) + detail::prod_u64(a.y.raw(), b.y.raw()) +
                            detail::prod_u64(a.z.raw(), b.z.raw()));
}

// Dot product in the operands' format: exact sum, rounded once, wrapped on overflow.
template <int I, int F>
[[nodiscard]] constexpr q<I, F> dot(vec3<q<I, F>> a, vec3<q<I, F>> b) {
    using T = q<I, F>;
    return T::from_raw(detail::wrap_to<typename T::storage>(detail::shr_round(dot_exact(a, b), F)));
}

// Dot product of 16-bit-format vectors in 32-bit arithmetic: raw sum with 2F fraction bits.
// For q2_14 unit vectors |result| <= 2^28 (<= 3 * 2^28 for any components within +-1.0), so it never
// overflows; arbitrary raws up to +-2^15 can pass 2^31 and then wrap modulo 2^32 (no UB).
template <int I, int F>
[[nodiscard]] constexpr std::int32_t dot_raw32(vec3<q<I, F>> a, vec3<q<I, F>> b) {
    static_assert(I + F <= 16, "dot_raw32 is for 16-bit formats");
    auto p = [](std::int32_t u, std::int32_t v) { return static_cast<std::uint32_t>(u * v); };  // |u*v| <= 2^30
    return detail::wrap_to<std::int32_t>(p(a.x.raw(), b.x.raw()) + p(a.y.raw(), b.y.raw()) +
                                         p(a.z.raw(), b.z.raw()));
}

template <int I, int F>
[[nodiscard]] constexpr vec3<q<I, F>> cross(vec3<q<I, F>> a, vec3<q<I, F>> b) {
    using T = q<I, F>;
    auto c = [](std::int64_t p) { return T::from_raw(detail::wrap_to<typename T::storage>(detail::shr_round(p, F))); };
    auto d = [](std::int64_t p, std::int64_t r) {  // p - r modulo 2^64 (exact unless raws near +-2^31)
        return detail::sum_wrap(static_cast<std::uint64_t>(p) - static_cast<std::uint64_t>(r));
    };
    return {c(d(std::int64_t(a.y.raw()) * b.z.raw(), std::int64_t(a.z.raw()) * b.y.raw())),
            c(d(std::int64_t(a.z.raw()) * b.x.raw(), std::int64_t(a.x.raw()) * b.z.raw())),
            c(d(std::int64_t(a.x.raw()) * b.y.raw(), std::int64_t(a.y.raw()) * b.x.raw()))};
}

template <int I, int F>
[[nodiscard]] constexpr vec3<q<I, F>> scale(vec3<q<I, F>> v, q<I, F> s) {
    return {v.x * s, v.y * s, v.z * s};
}

} // namespace q3d
