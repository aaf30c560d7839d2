// q3d/math/intdiv.hpp - integer division with a named rounding: the one home of q3d's set-up divisions.
//
// Format: plain integers (no fraction bits; callers scale the numerator). Divisor d > 0.
//   floor_div(n, d)            floor(n / d)                      (toward -infinity)
//   ceil_div(n, d)             ceil(n / d)                       (toward +infinity)
//   round_half_up_div(n, d)    nearest, ties toward +infinity    = floor((n + d/2) / d)
//   round_half_away_div(n, d)  nearest, ties away from zero
// Each exists for int64 and, when BOTH operands are int32, for int32 (a template that only matches
// int32 arguments, so a mixed call such as floor_div(int64, 2) takes the int64 one and never narrows).
//
// Exact: every result is the exactly rounded quotient (error 0; tests/math/test_intdiv.cpp checks
// every int16 numerator against every divisor 1..256, every divisor 1..32767 against the boundary
// numerators, boundary sets of both widths and seeded sweeps, all against a 128-bit reference).
// Overflow: none for any n and any d > 0 (the rounding step works on the remainder, so n + d/2 is
// never formed); every result fits the operand type. d <= 0 is a caller bug; it returns 0 (defined,
// never a trap) rather than dividing.
//
// Cost: the int64 forms take a 32-bit division when n fits int32 and d <= INT32_MAX (on a Cortex-M0
// __aeabi_idivmod, ~10x cheaper than __aeabi_ldivmod; on x86-64 a 32-bit idiv), and one 64-bit
// division otherwise. One quotient + remainder per call (C++ / and % of the same operands compile
// to one division). Set-up only: none of this runs per pixel.
#pragma once
#include <cstdint>
#include <type_traits>

namespace q3d {

namespace detail {

// floor quotient q and remainder r of n / d: n = q*d + r, 0 <= r < d. d > 0.
template <class Int>
struct floor_qr {
    Int q, r;
};

template <class Int>
[[nodiscard]] constexpr floor_qr<Int> floor_divmod_n(Int n, Int d) {
    if (d <= 0) return {0, 0};
    Int q = n / d, r = n % d;  // truncated; r has the sign of n
    if (r < 0) {
        --q;
        r += d;
    }
    return {q, r};
}

// The int64 quotient with the 32-bit fast path.
[[nodiscard]] constexpr floor_qr<std::int64_t> floor_divmod(std::int64_t n, std::int64_t d) {
    if (n >= INT32_MIN && n <= INT32_MAX && d <= INT32_MAX) {
        const floor_qr<std::int32_t> t = floor_divmod_n(static_cast<std::int32_t>(n), static_cast<std::int32_t>(d));
        return {t.q, t.r};
    }
    return floor_divmod_n(n, d);
}
[[nodiscard]] constexpr floor_qr<std::int32_t> floor_divmod(std::int32_t n, std::int32_t d) {
    return floor_divmod_n(n, d);
}

// The rounding steps, on the floor quotient (no overflow: each increment stays <= the exact result;
// r == 0 never rounds up, which also keeps d <= 0 at 0).
template <class Int>
[[nodiscard]] constexpr Int ceil_of(floor_qr<Int> f) { return f.q + (f.r != 0 ? 1 : 0); }
template <class Int>
[[nodiscard]] constexpr Int half_up_of(floor_qr<Int> f, Int d) { return f.q + (f.r != 0 && f.r >= d - f.r ? 1 : 0); }
template <class Int>
[[nodiscard]] constexpr Int half_away_of(floor_qr<Int> f, Int d, bool negative) {
    // A negative quotient's tie (2r == d) rounds down, away from zero.
    return f.q + (f.r != 0 && (negative ? f.r > d - f.r : f.r >= d - f.r) ? 1 : 0);
}

template <class T>
using if_int32 = std::enable_if_t<std::is_same_v<T, std::int32_t>, int>;

} // namespace detail

[[nodiscard]] constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) { return detail::floor_divmod(n, d).q; }
[[nodiscard]] constexpr std::int64_t ceil_div(std::int64_t n, std::int64_t d) {
    return detail::ceil_of(detail::floor_divmod(n, d));
}
[[nodiscard]] constexpr std::int64_t round_half_up_div(std::int64_t n, std::int64_t d) {
    return detail::half_up_of(detail::floor_divmod(n, d), d);
}
[[nodiscard]] constexpr std::int64_t round_half_away_div(std::int64_t n, std::int64_t d) {
    return detail::half_away_of(detail::floor_divmod(n, d), d, n < 0);
}

// The same four for two int32 operands (32-bit division only).
template <class T, detail::if_int32<T> = 0>
[[nodiscard]] constexpr std::int32_t floor_div(T n, T d) { return detail::floor_divmod(n, d).q; }
template <class T, detail::if_int32<T> = 0>
[[nodiscard]] constexpr std::int32_t ceil_div(T n, T d) { return detail::ceil_of(detail::floor_divmod(n, d)); }
template <class T, detail::if_int32<T> = 0>
[[nodiscard]] constexpr std::int32_t round_half_up_div(T n, T d) {
    return detail::half_up_of(detail::floor_divmod(n, d), d);
}
template <class T, detail::if_int32<T> = 0>
[[nodiscard]] constexpr std::int32_t round_half_away_div(T n, T d) {
    return detail::half_away_of(detail::floor_divmod(n, d), d, n < 0);
}

} // namespace q3d
