// q3d/math/pow.hpp - t^n for specular highlights, t in [0, 1], integer n.
//
// Format: t and the result are unsigned "1.15" values in a uint32: value = raw / 32768, range
//   0..32768 with 32768 = 1.0 exactly. Inputs above 32768 are saturated to 1.0.
// pow_unit_int(t, n): repeated squaring, every product rounded to nearest (ties up) back to 1.15:
//   (a * b + 2^14) >> 15 with a, b <= 2^15, so each product is < 2^31. PER-PIXEL safe: 32-bit ops,
//   at most 2 * bit_length(n) multiplies (<= 22 for n <= 1024). n = 0 gives 1.0 (also for t = 0).
//   Rounding errors grow with n (each squaring doubles the error carried in): measured bounds per n
//   in docs/fixed-point.md (q3d_math_report, exhaustive over every t for n = 1..256 and more).
// pow_table: t^n from a caller-owned table of 2^bits + 1 uint16 entries (bits 1..15), entry i =
//   round((i / 2^bits)^n * 32768) computed once per draw with 64-bit setup arithmetic (Q.30 squaring,
//   error < 2^-20 before the final rounding); lookup() interpolates linearly between entries with
//   32-bit ops (one 16x16->32 multiply): PER-PIXEL safe. Error is the table's interpolation error,
//   ~2^-2bits * n^2 / 8 (measured per n and bits in docs/fixed-point.md: 6/255 at 256 entries
//   and n = 128, 0.46/255 at 1024 entries). A default-constructed table is the identity t^1.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/status.hpp"

namespace q3d {

inline constexpr std::uint32_t unit15_one = 32768;

// (a * b) / 2^15 rounded to nearest, ties up; a, b in 0..32768.
[[nodiscard]] constexpr std::uint32_t mul_unit15(std::uint32_t a, std::uint32_t b) {
    return (a * b + 16384u) >> 15;
}

[[nodiscard]] constexpr std::uint32_t pow_unit_int(std::uint32_t t, std::uint32_t n) {
    std::uint32_t base = t < unit15_one ? t : unit15_one;
    std::uint32_t result = unit15_one;
    while (n != 0) {
        if (n & 1u) result = mul_unit15(result, base);
        n >>= 1;
        if (n != 0) base = mul_unit15(base, base);
    }
    return result;
}

class pow_table {
public:
    // The identity table (t^1, bits = 1): usable before build().
    constexpr pow_table() = default;

    [[nodiscard]] static constexpr std::size_t entries_for(int bits) {
        return (bits >= 1 && bits <= 15) ? (std::size_t(1) << bits) + 1 : 0;
    }

    // The smallest bits (1..15) whose interpolation error bound 32768 * n(n-1) / (8 * 4^bits) stays
    // within half an 8-bit output LSB (<= 64 LSB of 1.15): about 3 + log2(n); n = 64
    // gives 9, n = 256 gives 11. Exponents above 4096 get 15 (a direct, exactly rounded table).
    [[nodiscard]] static constexpr int bits_for(std::uint32_t n) {
        const std::uint64_t need = std::uint64_t(n) * (n > 0 ? n - 1 : 0) * 32768u / 8u;  // <= 64 * 4^bits
        int b = 1;
        while (b < 15 && need > (std::uint64_t(64) << (2 * b))) ++b;
        return b;
    }

    // Fills storage[0 .. 2^bits] with t^n and points this table at it. status::bad_argument for a
    // null storage or bits outside 1..15, status::buffer_too_small when count < entries_for(bits);
    // on failure the table is unchanged. Setup cost: (2^bits + 1) * 2 * bit_length(n) 64-bit
    // multiplies (per draw, not per pixel).
    [[nodiscard]] status build(std::uint16_t* storage, std::size_t count, int bits, std::uint32_t n);

    // t^n for t in 0..32768 (above: saturated), interpolated; 32-bit ops, no branches but a min.
    [[nodiscard]] constexpr std::uint32_t lookup(std::uint32_t t) const {
        t = t < unit15_one ? t : unit15_one;
        const int s = 15 - bits_;
        const std::uint32_t last = (1u << bits_) - 1u;
        const std::uint32_t i = (t >> s) < last ? (t >> s) : last;  // t = 1.0 uses the last interval
        const std::uint32_t f = t - (i << s);                        // 0 .. 2^s
        const std::uint32_t a = entries_[i], b = entries_[i + 1];    // a <= b: t^n increases
        return a + (((b - a) * f + ((1u << s) >> 1)) >> s);
    }

    [[nodiscard]] constexpr int bits() const { return bits_; }
    [[nodiscard]] constexpr std::uint32_t exponent() const { return n_; }
    [[nodiscard]] constexpr const std::uint16_t* entries() const { return entries_; }

private:
    static constexpr std::uint16_t identity_[3] = {0, 16384, 32768};
    const std::uint16_t* entries_ = identity_;
    int bits_ = 1;
    std::uint32_t n_ = 1;
};

} // namespace q3d
