// tests/math/measure.cpp - see measure.hpp.
#include "measure.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "q3d/math/isqrt.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/math/trig.hpp"

namespace q3d_test {

namespace {
constexpr double two_pi = 6.283185307179586476925286766559;

template <class F>
error_stat over_angles(F f, bool cosine, double scale) {
    error_stat e;
    for (std::uint32_t a = 0; a < 65536; ++a) {
        const double x = two_pi * a / 65536.0;
        const double exact = (cosine ? std::cos(x) : std::sin(x)) * scale;
        const double got = f(static_cast<std::uint16_t>(a));
        e.add(std::fabs(got - exact), std::fabs(got - std::nearbyint(exact)), a);
    }
    return e;
}

// Mantissa error of a scaled_u16 against the exact value. double is enough: the wanted value is
// ~2^16 and double carries it to ~2^-36, far below the 1/1000 LSB the table prints.
void add_scaled(error_stat& e, q3d::scaled_u16 r, double exact, std::uint64_t input) {
    const double want = std::ldexp(exact, r.shift);  // in LSB of m
    const double got = r.m;
    e.add(std::fabs(got - want), std::fabs(got - std::nearbyint(want)), input);
}

void add_rsqrt(error_stat& e, std::uint32_t x) { add_scaled(e, q3d::rsqrt32(x), 1.0 / std::sqrt(double(x)), x); }
void add_recip(error_stat& e, std::uint32_t x) { add_scaled(e, q3d::recip32(x), 1.0 / x, x); }

std::uint64_t pack3(std::int32_t x, std::int32_t y, std::int32_t z) {
    return (std::uint64_t(std::uint16_t(x)) << 32) | (std::uint64_t(std::uint16_t(y)) << 16) | std::uint16_t(z);
}

void add_normalize_n(error_stat& e, std::int32_t x, std::int32_t y, std::int32_t z) {
    const q3d::vec3_n n = q3d::normalize_n(x, y, z);
    const double len = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
    if (len == 0) return;
    const double ref[3] = {x / len * 16384.0, y / len * 16384.0, z / len * 16384.0};
    const double got[3] = {double(n.x.raw()), double(n.y.raw()), double(n.z.raw())};
    for (int i = 0; i < 3; ++i) e.add(std::fabs(got[i] - ref[i]), std::fabs(got[i] - std::nearbyint(ref[i])), pack3(x, y, z));
}
} // namespace

void error_stat::add(double err, double int_err, std::uint64_t input) {
    ++count;
    if (err > max_err) { max_err = err; worst = input; }
    if (int_err > max_int_err) max_int_err = int_err;
}

void error_stat::merge(const error_stat& o) {
    if (o.max_err > max_err) { max_err = o.max_err; worst = o.worst; }
    if (o.max_int_err > max_int_err) max_int_err = o.max_int_err;
    count += o.count;
}

error_stat sin_q2_14_error() { return over_angles([](std::uint16_t a) { return double(q3d::sin_q2_14(a).raw()); }, false, 16384.0); }
error_stat cos_q2_14_error() { return over_angles([](std::uint16_t a) { return double(q3d::cos_q2_14(a).raw()); }, true, 16384.0); }
error_stat sin_q16_16_error() { return over_angles([](std::uint16_t a) { return double(q3d::sin_q16_16(a).raw()); }, false, 65536.0); }
error_stat cos_q16_16_error() { return over_angles([](std::uint16_t a) { return double(q3d::cos_q16_16(a).raw()); }, true, 65536.0); }

error_stat rsqrt_error_range(std::uint32_t lo, std::uint32_t hi) {
    error_stat e;
    for (std::uint64_t x = lo; x <= hi; ++x) add_rsqrt(e, static_cast<std::uint32_t>(x));
    return e;
}
error_stat rsqrt_error_mantissas() {
    error_stat e;
    for (std::uint32_t m = 1u << 14; m < (1u << 16); ++m) add_rsqrt(e, m << 16);
    return e;
}
error_stat rsqrt_error_random(std::uint64_t seed, std::uint32_t count) {
    error_stat e;
    std::mt19937_64 rng(seed);
    for (std::uint32_t i = 0; i < count; ++i) add_rsqrt(e, static_cast<std::uint32_t>(rng()) | 1u);
    return e;
}
error_stat rsqrt_error_lines() {
    error_stat e;
    for (std::uint32_t top = 128; top < 256; ++top)  // 1 and the 7 index bits
        for (std::uint32_t r = 0; r < 65536; ++r)
            for (std::uint32_t hi = 0; hi < 2; ++hi) {
                const std::uint32_t u = ((top << 16) | r) << (7 + hi);
                add_rsqrt(e, u);
                add_rsqrt(e, u | ((1u << (7 + hi)) - 1u));
            }
    return e;
}
error_stat recip_error_range(std::uint32_t lo, std::uint32_t hi) {
    error_stat e;
    for (std::uint64_t x = lo; x <= hi; ++x) add_recip(e, static_cast<std::uint32_t>(x));
    return e;
}
error_stat recip_error_mantissas() {
    error_stat e;
    for (std::uint32_t m = 1u << 15; m < (1u << 16); ++m) add_recip(e, m << 16);
    return e;
}
error_stat recip_error_random(std::uint64_t seed, std::uint32_t count) {
    error_stat e;
    std::mt19937_64 rng(seed);
    for (std::uint32_t i = 0; i < count; ++i) add_recip(e, static_cast<std::uint32_t>(rng()) | 1u);
    return e;
}

error_stat recip_q16_16_rel_error(std::uint64_t seed, std::uint32_t count) {
    error_stat e;
    std::mt19937_64 rng(seed);
    for (std::uint32_t i = 0; i < count; ++i) {
        // Magnitudes 3 .. 2^31 - 1 spread over every octave, both signs.
        std::int32_t raw = static_cast<std::int32_t>((rng() & 0x7FFFFFFFu) >> (rng() % 30));
        if (raw < 3) raw = 3;
        if (rng() & 1) raw = -raw;
        const double exact = 4294967296.0 / raw;
        const double got = q3d::recip_q16_16(q3d::q16_16::from_raw(raw)).raw();
        const double unit = std::fabs(exact) > 65536.0 ? std::fabs(exact) / 65536.0 : 1.0;
        e.add(std::fabs(got - exact) / unit, std::fabs(got - std::nearbyint(exact)) / unit, static_cast<std::uint32_t>(raw));
    }
    return e;
}

error_stat normalize_n_error_cube(int r) {
    error_stat e;
    for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
            for (int z = -r; z <= r; ++z) add_normalize_n(e, x, y, z);
    return e;
}
error_stat normalize_n_error_axes() {
    error_stat e;
    for (std::int32_t c = -32767; c <= 32767; ++c) {
        add_normalize_n(e, c, 0, 0);
        add_normalize_n(e, 0, c, 0);
        add_normalize_n(e, 0, 0, c);
        add_normalize_n(e, c, c, c);
        add_normalize_n(e, c, 32767, -c / 2);
    }
    return e;
}
error_stat normalize_n_error_random(std::uint64_t seed, std::uint32_t count) {
    error_stat e;
    std::mt19937_64 rng(seed);
    for (std::uint32_t i = 0; i < count; ++i) {
        const int sh = static_cast<int>(rng() % 15);  // shorter and shorter vectors
        auto c = [&] { return (static_cast<std::int32_t>(rng() % 65535u) - 32767) >> sh; };
        const std::int32_t x = c(), y = c(), z = c();
        add_normalize_n(e, x, y, z);
    }
    return e;
}

error_stat normalize_setup_error(std::uint64_t seed, std::uint32_t count, bool q16_output) {
    error_stat e;
    std::mt19937_64 rng(seed);
    for (std::uint32_t i = 0; i < count; ++i) {
        auto c = [&]() -> std::int32_t {
            if (rng() % 64 == 0) return INT32_MIN;
            const std::int64_t mag = static_cast<std::int64_t>((rng() & 0x7FFFFFFFu) >> (rng() % 31));
            return static_cast<std::int32_t>((rng() & 1) ? -mag : mag);
        };
        const std::int32_t r[3] = {c(), c(), c()};
        const q3d::vec3_16 v{q3d::q16_16::from_raw(r[0]), q3d::q16_16::from_raw(r[1]), q3d::q16_16::from_raw(r[2])};
        const long double len = std::sqrt((long double)r[0] * r[0] + (long double)r[1] * r[1] + (long double)r[2] * r[2]);
        if (len == 0) continue;
        const double scale = q16_output ? 65536.0 : 16384.0;
        double got[3];
        if (q16_output) {
            const q3d::vec3_16 n = q3d::normalize_16(v);
            got[0] = n.x.raw(); got[1] = n.y.raw(); got[2] = n.z.raw();
        } else {
            const q3d::vec3_n n = q3d::normalize(v);
            got[0] = n.x.raw(); got[1] = n.y.raw(); got[2] = n.z.raw();
        }
        for (int k = 0; k < 3; ++k) {
            const double ref = static_cast<double>(r[k] / len * scale);
            e.add(std::fabs(got[k] - ref), std::fabs(got[k] - std::nearbyint(ref)), i);
        }
    }
    return e;
}

error_stat pow_int_error(std::uint32_t n) {
    error_stat e;
    for (std::uint32_t t = 0; t <= 32768; ++t) {
        const double exact = std::pow(t / 32768.0, static_cast<double>(n)) * 32768.0;
        const double got = q3d::pow_unit_int(t, n);
        e.add(std::fabs(got - exact), std::fabs(got - std::nearbyint(exact)), t);
    }
    return e;
}

error_stat pow_table_error(int bits, std::uint32_t n) {
    error_stat e;
    static std::uint16_t storage[(1u << 15) + 1];
    q3d::pow_table table;
    if (table.build(storage, sizeof storage / sizeof storage[0], bits, n) != q3d::status::ok) return e;
    for (std::uint32_t t = 0; t <= 32768; ++t) {
        const double exact = std::pow(t / 32768.0, static_cast<double>(n)) * 32768.0;
        const double got = table.lookup(t);
        e.add(std::fabs(got - exact), std::fabs(got - std::nearbyint(exact)), t);
    }
    return e;
}

error_stat isqrt32_error_range(std::uint32_t lo, std::uint32_t hi) {
    error_stat e;
    for (std::uint64_t x = lo; x <= hi; ++x) {
        const std::uint64_t r = q3d::isqrt32(static_cast<std::uint32_t>(x));
        const bool ok = r * r <= x && (r + 1) * (r + 1) > x;
        e.add(ok ? 0 : 1, ok ? 0 : 1, x);
    }
    return e;
}
error_stat isqrt32_error_squares() {
    error_stat e;
    for (std::uint64_t k = 1; k < 65536; ++k) {
        for (std::uint64_t x : {k * k - 1, k * k, k * k + 1}) {
            const std::uint64_t r = q3d::isqrt32(static_cast<std::uint32_t>(x));
            const bool ok = r * r <= x && (r + 1) * (r + 1) > x;
            e.add(ok ? 0 : 1, ok ? 0 : 1, x);
        }
    }
    for (std::uint64_t x : {0xFFFFFFFFull, 0xFFFE0001ull, 0xFFFE0000ull, 0ull}) {
        const std::uint64_t r = q3d::isqrt32(static_cast<std::uint32_t>(x));
        const bool ok = r * r <= x && (r + 1) * (r + 1) > x;
        e.add(ok ? 0 : 1, ok ? 0 : 1, x);
    }
    return e;
}
error_stat isqrt64_error_random(std::uint64_t seed, std::uint32_t count) {
    error_stat e;
    std::mt19937_64 rng(seed);
    auto check = [&](std::uint64_t x) {
        const unsigned __int128 r = q3d::isqrt64(x);
        const bool ok = r * r <= x && (r + 1) * (r + 1) > x;
        e.add(ok ? 0 : 1, ok ? 0 : 1, x);
    };
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint64_t x = rng() >> (rng() % 64);
        check(x);
        const std::uint64_t k = x >> 32;  // around squares too
        check(k * k);
        if (k > 0) check(k * k - 1);
    }
    for (std::uint64_t x : {0ull, 1ull, ~0ull, ~0ull - 1, 0xFFFFFFFE00000001ull, 0xFFFFFFFE00000000ull}) check(x);
    return e;
}

std::string describe(const error_stat& e) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "max %.4f LSB (integer %.0f), worst input 0x%llx, %llu inputs", e.max_err,
                  e.max_int_err, static_cast<unsigned long long>(e.worst), static_cast<unsigned long long>(e.count));
    return buf;
}

} // namespace q3d_test
