// The library's version, for tools and firmware logs.
#include "q3d/version.hpp"

namespace q3d {
const char* version_string() { return "0.1.0"; }
} // namespace q3d
