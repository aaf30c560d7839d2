// lib/src/math/pow_table.cpp - building the per-draw t^n table (see q3d/math/pow.hpp).
#include "q3d/math/pow.hpp"

namespace q3d {

namespace {

// x^n for x in Q.30 (0 .. 2^30), by squaring with 64-bit products rounded to nearest: the error
// stays below n * 2^-30, far under the final rounding to 1.15.
std::uint64_t pow_q30(std::uint64_t x, std::uint32_t n) {
    constexpr std::uint64_t one = std::uint64_t(1) << 30, half = one >> 1;
    std::uint64_t result = one;
    while (n != 0) {
        if (n & 1u) result = (result * x + half) >> 30;
        n >>= 1;
        if (n != 0) x = (x * x + half) >> 30;
    }
    return result;
}

} // namespace

status pow_table::build(std::uint16_t* storage, std::size_t count, int bits, std::uint32_t n) {
    if (storage == nullptr || bits < 1 || bits > 15) return status::bad_argument;
    const std::size_t entries = entries_for(bits);
    if (count < entries) return status::buffer_too_small;
    for (std::size_t i = 0; i < entries; ++i) {
        const std::uint64_t x = std::uint64_t(i) << (30 - bits);
        storage[i] = static_cast<std::uint16_t>((pow_q30(x, n) + (1u << 14)) >> 15);
    }
    entries_ = storage;
    bits_ = bits;
    n_ = n;
    return status::ok;
}

} // namespace q3d
