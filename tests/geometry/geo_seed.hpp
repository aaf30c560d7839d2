// The seed of a geometry sweep: the suite's shared helper (tests/support/q3d_seed.hpp).
#pragma once
#include "q3d_seed.hpp"

namespace geo_test {
using q3d_test::seed;
} // namespace geo_test
