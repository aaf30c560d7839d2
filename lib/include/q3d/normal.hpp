// q3d/normal.hpp - the one format of normals and unit vectors: q2_14.
//
// Why q2_14 (value = raw / 16384, range [-2, 2)):
//   - +1.0 and -1.0 are exact (16384, -16384); q1_15 cannot hold +1.0, so an axis-aligned normal
//     would already be off by one LSB.
//   - 16 bits per component: a mesh normal costs 6 bytes of flash, a span varying fits the 16-bit
//     varying contract of raster/span.hpp.
//   - The product of two components is at most 2^28 in magnitude, so a dot product of two unit
//     vectors (|N.L| <= 1.0 = 2^28 in 2.28) fits a 32-bit int with room for a sum of three products;
//     per-pixel lighting needs only 16x16->32 multiplies.
//   - 14 fraction bits resolve ~0.0035 degrees, far finer than 8-bit colour output can show.
// A unit vector made by normalize_n() (math/normalize.hpp) has each component within its documented
// error bound of the exact one and never outside [-16384, 16384].
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/vec.hpp"

namespace q3d {

using normal_t = q2_14;
using normal3 = vec3_n;  // vec3<q2_14>

inline constexpr int normal_frac_bits = 14;
inline constexpr std::int32_t normal_one_raw = 16384;  // 1.0 in q2_14

// The defined result of normalising a zero vector: +z (towards a viewer looking down -z).
inline constexpr normal3 normal_default = {q2_14::from_raw(0), q2_14::from_raw(0), q2_14::from_raw(16384)};

} // namespace q3d
