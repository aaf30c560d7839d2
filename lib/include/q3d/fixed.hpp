// q3d/fixed.hpp - the Q-format fixed-point type, named by its layout.
//
// q<I, F> holds a signed value with I integer bits (the sign bit counted among them, as in CMSIS's
// "1.15" for q15_t) and F fraction bits, in I + F bits of storage:  value = raw / 2^F.
//   q16_16: 32-bit, range [-32768, 32768)       q2_14: 16-bit, range [-2, 2), 1.0 = 16384 exactly
//   q1_15 : 16-bit, range [-1, 1) (CMSIS q15)   q8_8 : 16-bit, range [-128, 128)
//
// Storage is the smallest of int8/16/32 that holds I + F bits; `wide` is twice as wide and holds any
// product of two raws. There is no floating point here, not even constexpr conversions: constants come
// from integer literals (q16_16::from_int(3), q16_16::ratio(1, 3)); host code converts in host_sim/.
//
// Arithmetic contract (every operation is constexpr and free of undefined behaviour):
//   +, -, unary -      modular (two's complement wrap, computed in unsigned), like the hardware.
//   add_sat, sub_sat   saturate to [min, max].
//   *                  exact product rounded to nearest (ties toward +infinity), then wrapped.
//   mul_sat            the same product, saturated.
//   mul_floor          the product rounded toward -infinity (one shift; cheapest).
//   ratio(n, d)        n/d rounded to nearest (ties away from zero), saturated, exact for all int64
//                      n, d; d == 0 gives min() for n < 0, else max().
//   convert<I2,F2>()   rounds to nearest (ties toward +infinity) when dropping fraction bits, saturates
//                      when the target range is smaller. Exact when widening.
// Cost: for I + F <= 16, +, -, *, mul_sat, mul_floor, add_sat, sub_sat need only 32-bit operations and
// 16x16->32 multiplies (fit for per-pixel paths on a Cortex-M0). For 32-bit formats, * and mul_* use a
// 64-bit product (per-vertex / per-triangle only). ratio() and convert() are setup-grade (64-bit).
//
// Right shifts of negative values are arithmetic on every compiler q3d supports (GCC, Clang); the
// static_assert below makes a build fail where that would not hold, so results stay bit-identical.
#pragma once
#include <cstdint>
#include <type_traits>

namespace q3d {

static_assert((-1 >> 1) == -1, "q3d needs arithmetic right shift of negative integers");

namespace detail {

template <int Bits>
using int_for = std::conditional_t<
    (Bits <= 8), std::int8_t,
    std::conditional_t<(Bits <= 16), std::int16_t,
                       std::conditional_t<(Bits <= 32), std::int32_t, std::int64_t>>>;

// Wrap a wide value into a narrower signed type without undefined or implementation-defined behaviour.
template <class To, class From>
constexpr To wrap_to(From v) {
    using UTo = std::make_unsigned_t<To>;
    const UTo u = static_cast<UTo>(static_cast<std::make_unsigned_t<From>>(v));
    // Reinterpret the unsigned pattern as two's complement.
    constexpr UTo sign = static_cast<UTo>(UTo(1) << (sizeof(To) * 8 - 1));
    return (u & sign) ? static_cast<To>(-static_cast<To>(static_cast<UTo>(~u)) - 1) : static_cast<To>(u);
}

template <class To, class From>
constexpr To saturate_to(From v, std::int64_t lo, std::int64_t hi) {
    const std::int64_t w = static_cast<std::int64_t>(v);
    return static_cast<To>(w < lo ? lo : (w > hi ? hi : w));
}

// Shift right by s > 0 rounding to nearest, ties toward +infinity: floor((v + 2^(s-1)) / 2^s),
// computed as floor(v / 2^s) plus the bit below the cut, so it cannot overflow for any v.
// s <= 0 shifts left, wrapping modulo 2^64 (never needed by a q<> of <= 32 bits). Works on the
// 32-bit type too, so 16-bit formats round with 32-bit operations only.
template <class T>
constexpr T shr_round_t(T v, int s) {
    using U = std::make_unsigned_t<T>;
    if (s <= 0) return wrap_to<T>(static_cast<U>(static_cast<U>(v) << (-s)));
    return static_cast<T>((v >> s) + ((v >> (s - 1)) & 1));
}
constexpr std::int64_t shr_round(std::int64_t v, int s) { return shr_round_t<std::int64_t>(v, s); }

// |v| as unsigned, exact for the most negative value.
constexpr std::uint64_t magnitude(std::int64_t v) {
    return v < 0 ? std::uint64_t(0) - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

} // namespace detail

struct raw_t {
    explicit constexpr raw_t() = default;
};
// Tag for the raw-value constructor: q16_16(raw, 0x10000) is 1.0.
inline constexpr raw_t raw{};

template <int I, int F>
struct q {
    static_assert(I >= 1, "I counts the sign bit, so it is at least 1");
    static_assert(F >= 0 && I + F <= 32, "q3d's Q formats fit in 32 bits");

    static constexpr int int_bits = I;
    static constexpr int frac_bits = F;
    static constexpr int total_bits = I + F;
    using storage = detail::int_for<I + F>;
    using wide = detail::int_for<2 * (I + F)>;
    // The type products are formed and rounded in: 32-bit for 16-bit formats (16x16->32 only).
    using product = std::conditional_t<(I + F <= 16), std::int32_t, std::int64_t>;
    static constexpr std::int64_t raw_max = (std::int64_t(1) << (I + F - 1)) - 1;
    static constexpr std::int64_t raw_min = -(std::int64_t(1) << (I + F - 1));

    storage raw_value = 0;

    constexpr q() = default;
    constexpr q(raw_t, storage r) : raw_value(r) {}

    [[nodiscard]] constexpr storage raw() const { return raw_value; }
    [[nodiscard]] static constexpr q from_raw(storage r) { return q(q3d::raw, r); }
    [[nodiscard]] static constexpr q max() { return from_raw(static_cast<storage>(raw_max)); }
    [[nodiscard]] static constexpr q min() { return from_raw(static_cast<storage>(raw_min)); }
    [[nodiscard]] static constexpr q epsilon() { return from_raw(1); }

    // An integer, saturated to the range.
    [[nodiscard]] static constexpr q from_int(std::int64_t v) {
        const std::int64_t lim_hi = raw_max >> F, lim_lo = raw_min >> F;
        if (v > lim_hi) return max();
        if (v < lim_lo) return min();
        return from_raw(static_cast<storage>(v * (std::int64_t(1) << F)));
    }
    // num/den rounded to nearest (ties away from zero), saturated; exact for every int64 pair
    // (unsigned long division, no overflow). den == 0 gives min() for num < 0, else max().
    [[nodiscard]] static constexpr q ratio(std::int64_t num, std::int64_t den) {
        if (den == 0) return num < 0 ? min() : max();
        const bool neg = (num < 0) != (den < 0);
        const std::uint64_t ud = detail::magnitude(den);
        std::uint64_t quo = detail::magnitude(num) / ud, rem = detail::magnitude(num) % ud;
        if (quo > (std::uint64_t(1) << (I - 1))) return neg ? min() : max();
        for (int i = 0; i < F; ++i) {  // one fraction bit per step; rem < ud <= 2^63, so 2 * rem fits
            rem <<= 1;
            quo <<= 1;
            if (rem >= ud) { rem -= ud; quo |= 1u; }
        }
        if (rem >= ud - rem) ++quo;  // 2 * rem >= ud: round half away from zero
        if (!neg) return quo > std::uint64_t(raw_max) ? max() : from_raw(static_cast<storage>(quo));
        if (quo > detail::magnitude(raw_min)) return min();
        return from_raw(static_cast<storage>(-static_cast<std::int64_t>(quo)));
    }
    // 1.0, or max() when 1.0 is not representable (q1_F).
    [[nodiscard]] static constexpr q one() { return from_int(1); }

    // Integer part, rounded toward -infinity.
    [[nodiscard]] constexpr std::int32_t floor_int() const { return static_cast<std::int32_t>(raw_value >> F); }
    // Nearest integer, ties toward +infinity.
    [[nodiscard]] constexpr std::int32_t round_int() const {
        return static_cast<std::int32_t>(detail::shr_round(raw_value, F));
    }

    template <int I2, int F2>
    [[nodiscard]] constexpr q<I2, F2> convert() const {
        using T = q<I2, F2>;
        const std::int64_t r = detail::shr_round(raw_value, F - F2);
        return T::from_raw(detail::saturate_to<typename T::storage>(r, T::raw_min, T::raw_max));
    }

    friend constexpr q operator+(q a, q b) {
        return from_raw(detail::wrap_to<storage>(static_cast<product>(product(a.raw_value) + b.raw_value)));
    }
    friend constexpr q operator-(q a, q b) {
        return from_raw(detail::wrap_to<storage>(static_cast<product>(product(a.raw_value) - b.raw_value)));
    }
    friend constexpr q operator-(q a) {
        return from_raw(detail::wrap_to<storage>(static_cast<product>(-product(a.raw_value))));
    }
    friend constexpr q operator*(q a, q b) {
        const product p = static_cast<product>(product(a.raw_value) * b.raw_value);
        return from_raw(detail::wrap_to<storage>(detail::shr_round_t<product>(p, F)));
    }
    constexpr q& operator+=(q b) { return *this = *this + b; }
    constexpr q& operator-=(q b) { return *this = *this - b; }
    constexpr q& operator*=(q b) { return *this = *this * b; }

    friend constexpr q add_sat(q a, q b) {
        return clamp_raw(static_cast<product>(product(a.raw_value) + b.raw_value));
    }
    friend constexpr q sub_sat(q a, q b) {
        return clamp_raw(static_cast<product>(product(a.raw_value) - b.raw_value));
    }
    friend constexpr q mul_sat(q a, q b) {
        // For I + F == 32 the product of two raws can reach 2^62, which still fits int64; for 16-bit
        // formats it is at most 2^30 and stays in 32 bits.
        const product p = static_cast<product>(product(a.raw_value) * b.raw_value);
        return clamp_raw(detail::shr_round_t<product>(p, F));
    }
    friend constexpr q mul_floor(q a, q b) {
        const product p = static_cast<product>(product(a.raw_value) * b.raw_value);
        return from_raw(detail::wrap_to<storage>(static_cast<product>(p >> F)));
    }

    // A product-typed value saturated to the range.
    [[nodiscard]] static constexpr q clamp_raw(product r) {
        const product lo = static_cast<product>(raw_min), hi = static_cast<product>(raw_max);
        return from_raw(static_cast<storage>(r < lo ? lo : (r > hi ? hi : r)));
    }

    friend constexpr bool operator==(q a, q b) { return a.raw_value == b.raw_value; }
    friend constexpr bool operator!=(q a, q b) { return a.raw_value != b.raw_value; }
    friend constexpr bool operator<(q a, q b) { return a.raw_value < b.raw_value; }
    friend constexpr bool operator<=(q a, q b) { return a.raw_value <= b.raw_value; }
    friend constexpr bool operator>(q a, q b) { return a.raw_value > b.raw_value; }
    friend constexpr bool operator>=(q a, q b) { return a.raw_value >= b.raw_value; }
};

using q16_16 = q<16, 16>;  // general 32-bit scalar: positions, matrices
using q2_14 = q<2, 14>;    // normals and unit vectors: +-1.0 exact (see normal.hpp)
using q1_15 = q<1, 15>;    // CMSIS q15: [-1, 1), intensities below 1
using q8_8 = q<8, 8>;
using q4_12 = q<4, 12>;
using q1_31 = q<1, 31>;    // CMSIS q31
using q8_24 = q<8, 24>;

// Product of two Q values of any formats, in the format the caller names, rounded to nearest.
template <class R, int I1, int F1, int I2, int F2>
[[nodiscard]] constexpr R mul_as(q<I1, F1> a, q<I2, F2> b) {
    const std::int64_t p = std::int64_t(a.raw()) * b.raw();
    const std::int64_t r = detail::shr_round(p, F1 + F2 - R::frac_bits);
    return R::from_raw(detail::wrap_to<typename R::storage>(r));
}

} // namespace q3d
