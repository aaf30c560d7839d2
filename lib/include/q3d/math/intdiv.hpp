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
//
// divisor_u31: division by one divisor a (1 <= a < 2^31) used many times, without dividing. Built
// once (v = floor((2^(31+b) - 1) / a), b = bit length of a, v in [2^31, 2^32): one 64/32 division on
// 64-bit CPUs, two 32-bit ones elsewhere, div_64_32_normalized);
// then each quotient is one 32x32->64 product and a 32-bit remainder check:
//   floor_divmod(n)   floor(n / a) and n - floor * a in [0, a), any int32 n;
//   half_up_frac(r,k) floor(r * 2^k / a + 1/2) for 0 <= r < a, 1 <= k <= 24 (in [0, 2^k]): the rounded
//                     fraction r / a with k bits, what a plane step needs after its whole part.
// Exact (error 0): the product underestimates the quotient by less than 1 (v <= 2^(31+b)/a < v + 2,
// so the error is < 2 * 2^31 / 2^(31+b) <= 1 for n, and < 2^(k-29) for the fraction), and the one
// remainder check fixes it; the remainder is formed modulo 2^32, exact because its true value lies
// in [0, 2a) < 2^32. tests/math/test_intdiv.cpp: every divisor up to 2^12 with every int16 n,
// boundary divisors, seeded sweeps, against the 128-bit reference.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/math/bits.hpp"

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

// The 64-bit product x * y as two 32-bit words, from 32-bit operations only where the CPU has no
// 32x32->64 multiply (Cortex-M0: four 16x16 products, no library call); one multiply on 64-bit CPUs.
struct u64_words {
    std::uint32_t hi, lo;
};
// From four 16x16->32 products (tested against the 64-bit product on every host).
[[nodiscard, gnu::always_inline]] constexpr inline u64_words mul_32x32_halves(std::uint32_t x, std::uint32_t y) {
    const std::uint32_t xl = x & 0xFFFFu, xh = x >> 16, yl = y & 0xFFFFu, yh = y >> 16;
    const std::uint32_t lh = xl * yh, hl = xh * yl;
    const std::uint32_t mid = ((xl * yl) >> 16) + (lh & 0xFFFFu) + (hl & 0xFFFFu);  // < 3 * 2^16
    return {xh * yh + (lh >> 16) + (hl >> 16) + (mid >> 16), x * y};
}
[[nodiscard, gnu::always_inline]] constexpr inline u64_words mul_32x32(std::uint32_t x, std::uint32_t y) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
    return mul_32x32_halves(x, y);  // Thumb-1: no long multiply
#else
    const std::uint64_t p = std::uint64_t(x) * y;
    return {static_cast<std::uint32_t>(p >> 32), static_cast<std::uint32_t>(p)};
#endif
}

// A uint32 bit pattern as int32 (two's complement), without the implementation-defined conversion.
[[nodiscard]] constexpr std::int32_t bits_as_int32(std::uint32_t u) {
    return (u & 0x80000000u) ? -static_cast<std::int32_t>(~u) - 1 : static_cast<std::int32_t>(u);
}

// floor((hi * 2^32 + lo) / d) for a normalised divisor d in [2^31, 2^32) and hi < d (the quotient fits
// 32 bits), from 32-bit operations: two quotient digits of 16 bits, each estimated from d's top half by
// a 32/16 division and corrected down (at most twice) against d's low half - long division in base
// 2^16 with a normalised divisor (Knuth's algorithm D). Exact; tests/math/test_intdiv.cpp compares it
// with the 64-bit division. Two 32-bit divisions instead of one 64-bit one, where that is a call.
[[nodiscard]] constexpr std::uint32_t div_64_32_normalized(std::uint32_t hi, std::uint32_t lo, std::uint32_t d) {
    const std::uint32_t dh = d >> 16, dl = d & 0xFFFFu;
    // One digit of (top * 2^16 + next16) / d, top < d; `top` becomes the remainder.
    const auto digit = [dh, dl, d](std::uint32_t& top, std::uint32_t next16) {
        std::uint32_t q = top / dh, r = top - q * dh;
        while (q > 0xFFFFu || q * dl > ((r << 16) | next16)) {
            --q;
            r += dh;
            if (r > 0xFFFFu) break;  // q * dl < 2^32 <= (r << 16): no further correction
        }
        top = ((top << 16) | next16) - q * d;  // modulo 2^32: the true remainder lies in [0, d)
        return q;
    };
    std::uint32_t top = hi;
    const std::uint32_t q1 = digit(top, lo >> 16);
    const std::uint32_t q0 = digit(top, lo & 0xFFFFu);
    return (q1 << 16) | q0;
}

// floor((2^(31+b) - 1) / a), b the bit length of a (1 <= a < 2^31): divisor_u31's multiplier, in
// [2^31, 2^32). Scaled by 2^(32-b) the divisor is normalised and the numerator is 2^63 - 2^(32-b).
[[nodiscard]] constexpr std::uint32_t reciprocal_u31(std::uint32_t a, int b) {
#if defined(__x86_64__) || defined(__aarch64__) || defined(_M_X64) || defined(_M_ARM64)
    return static_cast<std::uint32_t>(((std::uint64_t(1) << (31 + b)) - 1) / a);  // one instruction here
#else
    const int s = 32 - b;  // 1..31
    return div_64_32_normalized(0x7FFFFFFFu, 0xFFFFFFFFu << s, a << s);
#endif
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

// Division by an invariant divisor a, 1 <= a < 2^31 (see the header comment). 32-bit state.
class divisor_u31 {
public:
    explicit constexpr divisor_u31(std::uint32_t a)
        : a_(a), b_(32 - clz32(a)), v_(detail::reciprocal_u31(a, b_)) {}

    [[nodiscard]] constexpr std::uint32_t value() const { return a_; }
    // v = floor((2^(31+b) - 1) / a) in [2^31, 2^32) and b, the bit length of a: 2^(31+b) / a - 2 < v.
    [[nodiscard]] constexpr std::uint32_t multiplier() const { return v_; }
    [[nodiscard]] constexpr int bits() const { return b_; }

    // floor(n / a) and its remainder in [0, a), for every int32 n.
    // Both are inlined: they run 6 times per plane of every triangle, and the call costs a fifth.
    [[nodiscard, gnu::always_inline]] constexpr detail::floor_qr<std::int32_t> floor_divmod(std::int32_t n) const {
        const std::uint32_t u = n < 0 ? 0u - static_cast<std::uint32_t>(n) : static_cast<std::uint32_t>(n);  // <= 2^31
        std::uint32_t q = detail::mul_32x32(u, v_).hi >> (b_ - 1);  // (u * v) >> (31 + b): q or q - 1
        std::uint32_t r = u - q * a_;                                                       // [0, 2a)
        if (r >= a_) {
            ++q;
            r -= a_;
        }
        if (n >= 0) return {static_cast<std::int32_t>(q), static_cast<std::int32_t>(r)};
        // -u = -q*a - r: floor is -q when r == 0, else -q - 1 with remainder a - r. q <= 2^31.
        return {detail::bits_as_int32(0u - q - (r != 0 ? 1u : 0u)), static_cast<std::int32_t>(r != 0 ? a_ - r : 0u)};
    }

    // floor(r * 2^k / a + 1/2) for 0 <= r < a, 1 <= k <= 24.
    [[nodiscard, gnu::always_inline]] constexpr std::uint32_t half_up_frac(std::uint32_t r, int k) const {
        // t = floor(r * 2^(k+1) / a); the rounded value is floor((t + 1) / 2).
        const detail::u64_words p = detail::mul_32x32(r, v_);
        const int sh = 30 + b_ - k;  // 7..60
        std::uint32_t t = sh >= 32 ? p.hi >> (sh - 32) : (p.hi << (32 - sh)) | (p.lo >> sh);  // t or t - 1
        if ((r << (k + 1)) - t * a_ >= a_) ++t;  // remainder modulo 2^32, true value in [0, 2a)
        return (t + 1) >> 1;
    }

private:
    std::uint32_t a_;
    int b_;
    std::uint32_t v_;
};

} // namespace q3d
