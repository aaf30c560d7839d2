// q3d/version.hpp - the library version.
#pragma once

namespace q3d {
inline constexpr int version_major = 0;
inline constexpr int version_minor = 1;
inline constexpr int version_patch = 0;
// "major.minor.patch", static storage.
const char* version_string();
} // namespace q3d
