// q3d/math/bits.hpp - bit counting used by the normalising shifts of recip/rsqrt.
//
// clz32(x): number of leading zero bits of x, 32 for x == 0 (defined, unlike __builtin_clz(0)).
// GCC/Clang: one CLZ instruction on ARMv7-M / x86 (Cortex-M0 has none: a short libgcc call); other
// compilers get a 5-step binary search. 32-bit operations only: per-pixel safe. Exact.
#pragma once
#include <cstdint>

namespace q3d {

[[nodiscard]] constexpr int clz32(std::uint32_t x) {
#if defined(__GNUC__) || defined(__clang__)
    return x == 0 ? 32 : __builtin_clz(x);
#else
    if (x == 0) return 32;
    int n = 0;
    if ((x >> 16) == 0) { n += 16; x <<= 16; }
    if ((x >> 24) == 0) { n += 8; x <<= 8; }
    if ((x >> 28) == 0) { n += 4; x <<= 4; }
    if ((x >> 30) == 0) { n += 2; x <<= 2; }
    if ((x >> 31) == 0) { n += 1; }
    return n;
#endif
}

} // namespace q3d
