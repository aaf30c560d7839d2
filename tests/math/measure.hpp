// tests/math/measure.hpp - error measurements of the math core against double precision.
//
// Shared by the GoogleTest suites (which assert the bounds) and q3d_math_report (which prints the
// table of docs/fixed-point.md), so the documented numbers and the tested ones come from one code.
// Every error is in LSB of the function's output format unless a name says otherwise.
#pragma once
#include <cstdint>
#include <string>

namespace q3d_test {

struct error_stat {
    double max_err = 0;          // largest |result - exact| in output LSB
    std::uint64_t worst = 0;     // an input reaching it (packed for vectors: see each function)
    std::uint64_t count = 0;     // inputs measured
    double max_int_err = 0;      // largest |result - round(exact)| (integer LSB)
    void add(double err, double int_err, std::uint64_t input);
    void merge(const error_stat& o);
};

// Binary-angle sine/cosine over all 65536 angles.
error_stat sin_q2_14_error();
error_stat cos_q2_14_error();
error_stat sin_q16_16_error();
error_stat cos_q16_16_error();

// rsqrt32 / recip32: error in LSB of the returned mantissa m, i.e. |m - 2^shift * f(x)|.
error_stat rsqrt_error_range(std::uint32_t lo, std::uint32_t hi);       // every x in [lo, hi]
error_stat rsqrt_error_mantissas();                                       // x = m << 16, m in [2^14, 2^16)
error_stat rsqrt_error_random(std::uint64_t seed, std::uint32_t count);  // uniform 32-bit x
// Every (interval, 16-bit position) of rsqrt32's lines, at both ends of the bits below them (its
// result depends on those two only, the exact value is monotone in the rest): every uint32 in effect.
error_stat rsqrt_error_lines();
error_stat recip_error_range(std::uint32_t lo, std::uint32_t hi);
error_stat recip_error_mantissas();                                       // x = m << 16, m in [2^15, 2^16)
error_stat recip_error_random(std::uint64_t seed, std::uint32_t count);
// recip_q16_16 over unsaturated inputs: error in q16_16 LSB where |1/x| <= 1.0, in units of 2^-16
// relative error (|r - 1/x| / |1/x| * 65536) where |1/x| > 1.0.
error_stat recip_q16_16_rel_error(std::uint64_t seed, std::uint32_t count);

// normalize_n: per-component error in q2_14 LSB.
error_stat normalize_n_error_cube(int r);                                 // all (x, y, z) in [-r, r]^3
error_stat normalize_n_error_axes();                                      // (c, 0, 0)-style, all c
error_stat normalize_n_error_random(std::uint64_t seed, std::uint32_t count);  // random magnitudes
// normalize / normalize_16 (setup): error in q2_14 / q16_16 LSB over random q16_16 vectors.
error_stat normalize_setup_error(std::uint64_t seed, std::uint32_t count, bool q16_output);

// t^n over every t in 0..32768, in 1.15 LSB (multiply by 255/32768 for 8-bit output LSB).
error_stat pow_int_error(std::uint32_t n);
error_stat pow_table_error(int bits, std::uint32_t n);

// isqrt: count of wrong results (max_err is the largest |result - floor(sqrt)|).
error_stat isqrt32_error_range(std::uint32_t lo, std::uint32_t hi);
error_stat isqrt32_error_squares();                       // k^2 - 1, k^2, k^2 + 1 for every k < 2^16
error_stat isqrt64_error_random(std::uint64_t seed, std::uint32_t count);

std::string describe(const error_stat& e);

} // namespace q3d_test
