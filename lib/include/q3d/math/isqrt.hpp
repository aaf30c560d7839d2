// q3d/math/isqrt.hpp - integer square roots, exact (floor).
//
// isqrt32(x) = floor(sqrt(x)) for every uint32 x: exact, no error. Digit-by-digit (two bits per
//   step, 16 steps of 32-bit shift/add/compare, no multiply): per-pixel safe (32-bit ops only).
// isqrt64(x) = floor(sqrt(x)) for every uint64 x: exact, 64-bit shifts/compares (32 steps):
//   per-vertex / per-triangle setup only.
// Both are constexpr and free of undefined behaviour for all inputs.
#pragma once
#include <cstdint>

namespace q3d {

namespace detail {
// Classic restoring square root: `bit` walks down the even powers of two.
template <class U>
constexpr U isqrt_digits(U x) {
    U root = 0;
    U bit = U(1) << (sizeof(U) * 8 - 2);
    while (bit > x) bit >>= 2;
    while (bit != 0) {
        if (x >= root + bit) {
            x -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return root;
}
} // namespace detail

// floor(sqrt(x)), exact. 32-bit operations only.
[[nodiscard]] constexpr std::uint32_t isqrt32(std::uint32_t x) { return detail::isqrt_digits<std::uint32_t>(x); }

// floor(sqrt(x)), exact; the result fits 32 bits. 64-bit operations (setup only).
[[nodiscard]] constexpr std::uint32_t isqrt64(std::uint64_t x) {
    return static_cast<std::uint32_t>(detail::isqrt_digits<std::uint64_t>(x));
}

} // namespace q3d
