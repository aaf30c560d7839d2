// tests/math/math_report.cpp - q3d_math_report: measures the math core against double precision and
// prints the error table of docs/fixed-point.md (markdown). Not a test: tests/math asserts the bounds.
//
// Usage: q3d_math_report [--quick | --exhaustive32]
//   Q3D_SEED=<n> replays the random sweeps; --quick stops the pow table at n = 64; --exhaustive32 only
//   measures recip32 and rsqrt32 over every uint32 (minutes in a Release build: used for the doc).
#include <cstdio>
#include <cstring>

#include "measure.hpp"
#include "seed.hpp"

using namespace q3d_test;

namespace {

void row(const char* name, const char* domain, const error_stat& e) {
    std::printf("| %s | %s | %.3f | %.0f | %llu |\n", name, domain, e.max_err, e.max_int_err,
                static_cast<unsigned long long>(e.count));
}

void pow_rows(bool quick) {
    std::printf("\n### t^n, every t in 0..32768 (1.15 LSB; 8-bit LSB = 1.15 LSB * 255 / 32768)\n\n");
    std::printf("| n | pow_unit_int | (8-bit) | table 2^6+1 | table 2^8+1 | (8-bit) | table 2^10+1 | (8-bit) |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    const unsigned ns[] = {1, 2, 3, 4, 8, 16, 32, 50, 64, 100, 128, 200, 256, 300, 512, 1000, 1024};
    for (unsigned n : ns) {
        if (quick && n > 64) break;
        const error_stat a = pow_int_error(n), t6 = pow_table_error(6, n), t8 = pow_table_error(8, n),
                         t10 = pow_table_error(10, n);
        std::printf("| %u | %.2f | %.3f | %.2f | %.2f | %.3f | %.2f | %.3f |\n", n, a.max_err, a.max_err * 255 / 32768,
                    t6.max_err, t8.max_err, t8.max_err * 255 / 32768, t10.max_err, t10.max_err * 255 / 32768);
    }
    // The worst case over every n in 1..256 for each method.
    error_stat all_int, all8, all10;
    for (unsigned n = 1; n <= (quick ? 64u : 256u); ++n) {
        all_int.merge(pow_int_error(n));
        all8.merge(pow_table_error(8, n));
        all10.merge(pow_table_error(10, n));
    }
    std::printf("| max over n = 1..%u | %.2f | %.3f | | %.2f | %.3f | %.2f | %.3f |\n", quick ? 64u : 256u,
                all_int.max_err, all_int.max_err * 255 / 32768, all8.max_err, all8.max_err * 255 / 32768,
                all10.max_err, all10.max_err * 255 / 32768);
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    if (argc > 1 && std::strcmp(argv[1], "--exhaustive32") == 0) {
        std::printf("| function | domain | max error (LSB) | max vs round(exact) (LSB) | inputs |\n|---|---|---|---|---|\n");
        row("recip32 (LSB of m)", "every uint32 x >= 1", recip_error_range(1, 0xFFFFFFFFu));
        row("rsqrt32 (LSB of m)", "every uint32 x >= 1", rsqrt_error_range(1, 0xFFFFFFFFu));
        return 0;
    }
    const std::uint64_t seed = sweep_seed("q3d_math_report");
    std::printf("\n| function | domain | max error (LSB) | max vs round(exact) (LSB) | inputs |\n");
    std::printf("|---|---|---|---|---|\n");
    row("isqrt32", "x in [0, 2^22]", isqrt32_error_range(0, 1u << 22));
    row("isqrt32", "k^2-1, k^2, k^2+1, k < 2^16; 2^32-1", isqrt32_error_squares());
    row("isqrt64", "10^6 random (all magnitudes), near squares", isqrt64_error_random(seed, 1000000));
    row("recip32 (LSB of m)", "x in [1, 2^17]", recip_error_range(1, 1u << 17));
    row("recip32 (LSB of m)", "m << 16, m in [2^15, 2^16)", recip_error_mantissas());
    row("recip32 (LSB of m)", "10^6 random uint32", recip_error_random(seed, 1000000));
    row("recip_q16_16 (LSB; 2^-16 rel. above 1.0)", "10^6 random raws, abs(raw) >= 3", recip_q16_16_rel_error(seed, 1000000));
    row("rsqrt32 (LSB of m)", "x in [1, 2^17]", rsqrt_error_range(1, 1u << 17));
    row("rsqrt32 (LSB of m)", "m << 16, m in [2^14, 2^16)", rsqrt_error_mantissas());
    row("rsqrt32 (LSB of m)", "every line position (every uint32 in effect)", rsqrt_error_lines());
    row("rsqrt32 (LSB of m)", "10^6 random uint32", rsqrt_error_random(seed, 1000000));
    row("normalize_n (q2_14 LSB)", "all of [-24, 24]^3", normalize_n_error_cube(24));
    row("normalize_n (q2_14 LSB)", "axes, diagonals, all c", normalize_n_error_axes());
    row("normalize_n (q2_14 LSB)", "10^6 random, lengths 2^0..2^15", normalize_n_error_random(seed, 1000000));
    row("normalize -> q2_14", "10^6 random q16_16 (INT32_MIN incl.)", normalize_setup_error(seed, 1000000, false));
    row("normalize_16 -> q16_16", "10^6 random q16_16 (INT32_MIN incl.)", normalize_setup_error(seed, 1000000, true));
    row("sin_q2_14", "all 65536 angles", sin_q2_14_error());
    row("cos_q2_14", "all 65536 angles", cos_q2_14_error());
    row("sin_q16_16", "all 65536 angles", sin_q16_16_error());
    row("cos_q16_16", "all 65536 angles", cos_q16_16_error());
    pow_rows(quick);
    return 0;
}
