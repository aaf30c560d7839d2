// q3d/math/bits.hpp - bit counting used by the normalising shifts of recip/rsqrt.
//
// clz32(x): number of leading zero bits of x, 32 for x == 0 (defined, unlike __builtin_clz(0)).
// GCC/Clang: one CLZ instruction on ARMv7-M / x86 (Cortex-M0 has none: a short libgcc call); other
// compilers get a 5-step binary search. 32-bit operations only: per-pixel safe. Exact.
// bit_length32(x): 32 - clz32(x), the number of bits of x (0 for 0). On CPUs without CLZ, for
// x >= 2^28 (the interpolated normals of the per-pixel normalisation are) a comparison and a 2-bit
// table in a constant: ARMv6-M has no CLZ instruction and libgcc's __clzsi2 costs ~20 instructions
// plus the call. Below 2^28, clz32. Exact (tests/math: every 16-bit x, every bit boundary).
// Q3D_MATH_HOT: forces a helper inline into the per-pixel loops that call it (GCC -Os keeps small
// functions out of line, and a call costs a Cortex-M0 about as much as the work).
#pragma once
#include <cstdint>

#if defined(__GNUC__)
#define Q3D_MATH_HOT [[gnu::always_inline]] inline
#else
#define Q3D_MATH_HOT inline
#endif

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

// Whether the CPU has a CLZ instruction (GCC/Clang on anything but ARMv6-M / ARMv8-M baseline):
// there clz32 is one instruction and the comparison paths below are not taken.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__ARM_ARCH_6M__) && !defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool clz_instruction = true;
#else
inline constexpr bool clz_instruction = false;
#endif

namespace detail {
// bit_length32 of an x >= 2^28 without CLZ: for t = x >> 28 in 1..15, bit_length(t) - 1 is the
// 2-bit field t of 0xFFFFAA50 (t = 1: 0, 2..3: 1, 4..7: 2, 8..15: 3).
[[nodiscard]] Q3D_MATH_HOT constexpr int bit_length_top(std::uint32_t x) {
    return 29 + static_cast<int>((0xFFFFAA50u >> ((x >> 27) & ~1u)) & 3u);
}
} // namespace detail

[[nodiscard]] Q3D_MATH_HOT constexpr int bit_length32(std::uint32_t x) {
    if constexpr (!clz_instruction) {
        if (x >= (1u << 28)) return detail::bit_length_top(x);
    }
    return 32 - clz32(x);
}

} // namespace q3d
