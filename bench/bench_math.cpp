// bench/bench_math.cpp - ns/op of the math core's per-pixel functions (Google Benchmark), and a
// fixed-count mode for callgrind instruction counts.
//
//   bench_math                                  Google Benchmark, ns/op
//   bench_math --callgrind NAME COUNT           calls q3d_bench_NAME COUNT times, nothing else: run
//       valgrind --tool=callgrind --toggle-collect='q3d_bench_NAME*' bench_math --callgrind NAME 1000000
//   and divide callgrind's "Collected" Ir by COUNT (each call includes ~5 Ir of call overhead).
//   NAME: rsqrt32 recip32 normalize_n pow_int16 pow_int64 pow_int256 pow_table8 pow_table10 sin_q2_14
//
// Inputs vary per call (an LCG) so nothing folds to a constant; the LCG costs ~1 ns and is part of
// every figure, including the "baseline" benchmark, which measures it alone.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "q3d/math/normalize.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/math/trig.hpp"

namespace {

std::uint32_t lcg(std::uint32_t& s) { return s = s * 1664525u + 1013904223u; }

std::uint16_t table8[257], table10[1025];
// Exponents are per-draw values at run time: volatile keeps the compiler from unrolling for a constant.
volatile std::uint32_t exponent16 = 16, exponent64 = 64, exponent256 = 256;
q3d::pow_table pow8, pow10;

void build_tables() {
    static bool done = false;
    if (done) return;
    if (pow8.build(table8, 257, 8, 64) != q3d::status::ok || pow10.build(table10, 1025, 10, 64) != q3d::status::ok)
        std::abort();
    done = true;
}

} // namespace

// The measured calls, not inlined so callgrind can toggle on them.
extern "C" {
__attribute__((noinline)) std::uint32_t q3d_bench_rsqrt32(std::uint32_t x) {
    const q3d::scaled_u16 r = q3d::rsqrt32(x);
    return r.m + static_cast<std::uint32_t>(r.shift);
}
__attribute__((noinline)) std::uint32_t q3d_bench_recip32(std::uint32_t x) {
    const q3d::scaled_u16 r = q3d::recip32(x);
    return r.m + static_cast<std::uint32_t>(r.shift);
}
__attribute__((noinline)) std::uint32_t q3d_bench_normalize_n(std::uint32_t x) {
    const auto c = [&](int sh) { return static_cast<std::int32_t>((x >> sh) & 0x7FFFu) - 16384; };
    const q3d::vec3_n n = q3d::normalize_n(c(0), c(10), c(17));
    return static_cast<std::uint32_t>(n.x.raw() + n.y.raw() + n.z.raw());
}
__attribute__((noinline)) std::uint32_t q3d_bench_pow_int16(std::uint32_t x) { return q3d::pow_unit_int(x & 0x7FFFu, exponent16); }
__attribute__((noinline)) std::uint32_t q3d_bench_pow_int64(std::uint32_t x) { return q3d::pow_unit_int(x & 0x7FFFu, exponent64); }
__attribute__((noinline)) std::uint32_t q3d_bench_pow_int256(std::uint32_t x) { return q3d::pow_unit_int(x & 0x7FFFu, exponent256); }
__attribute__((noinline)) std::uint32_t q3d_bench_pow_table8(std::uint32_t x) { return pow8.lookup(x & 0x7FFFu); }
__attribute__((noinline)) std::uint32_t q3d_bench_pow_table10(std::uint32_t x) { return pow10.lookup(x & 0x7FFFu); }
__attribute__((noinline)) std::uint32_t q3d_bench_sin_q2_14(std::uint32_t x) {
    return static_cast<std::uint32_t>(q3d::sin_q2_14(static_cast<std::uint16_t>(x)).raw());
}
__attribute__((noinline)) std::uint32_t q3d_bench_baseline(std::uint32_t x) { return x; }
}

namespace {

template <std::uint32_t (*F)(std::uint32_t)>
void run(benchmark::State& state) {
    build_tables();
    std::uint32_t s = 12345;
    for (auto _ : state) benchmark::DoNotOptimize(F(lcg(s)));
    state.SetItemsProcessed(state.iterations());
}

struct named {
    const char* name;
    std::uint32_t (*fn)(std::uint32_t);
};
const named functions[] = {
    {"rsqrt32", q3d_bench_rsqrt32},       {"recip32", q3d_bench_recip32},       {"normalize_n", q3d_bench_normalize_n},
    {"pow_int16", q3d_bench_pow_int16},   {"pow_int64", q3d_bench_pow_int64},   {"pow_int256", q3d_bench_pow_int256},
    {"pow_table8", q3d_bench_pow_table8}, {"pow_table10", q3d_bench_pow_table10}, {"sin_q2_14", q3d_bench_sin_q2_14},
    {"baseline", q3d_bench_baseline},
};

int callgrind_mode(const char* name, const char* count_text) {
    const unsigned long count = std::strtoul(count_text, nullptr, 10);
    for (const named& f : functions) {
        if (std::strcmp(f.name, name) != 0) continue;
        build_tables();
        std::uint32_t s = 12345, sink = 0;
        for (unsigned long i = 0; i < count; ++i) sink += f.fn(lcg(s));
        std::printf("%s x %lu done (%u)\n", name, count, sink);
        return 0;
    }
    std::fprintf(stderr, "q3d-sim: bench_math: unknown function '%s'\n", name);
    return 2;
}

} // namespace

BENCHMARK(run<q3d_bench_baseline>)->Name("baseline_lcg");
BENCHMARK(run<q3d_bench_rsqrt32>)->Name("rsqrt32");
BENCHMARK(run<q3d_bench_recip32>)->Name("recip32");
BENCHMARK(run<q3d_bench_normalize_n>)->Name("normalize_n");
BENCHMARK(run<q3d_bench_pow_int16>)->Name("pow_unit_int/n=16");
BENCHMARK(run<q3d_bench_pow_int64>)->Name("pow_unit_int/n=64");
BENCHMARK(run<q3d_bench_pow_int256>)->Name("pow_unit_int/n=256");
BENCHMARK(run<q3d_bench_pow_table8>)->Name("pow_table/bits=8");
BENCHMARK(run<q3d_bench_pow_table10>)->Name("pow_table/bits=10");
BENCHMARK(run<q3d_bench_sin_q2_14>)->Name("sin_q2_14");

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--callgrind") == 0) return callgrind_mode(argv[2], argv[3]);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
