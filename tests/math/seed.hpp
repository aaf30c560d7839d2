// tests/math/seed.hpp - the seed of the math sweeps: the suite's shared helper, one seed per process
// so that every sweep of a run replays with the same Q3D_SEED.
#pragma once
#include <cstdint>

#include "q3d_seed.hpp"

namespace q3d_test {

inline std::uint64_t sweep_seed(const char* what) {
    static const std::uint64_t seed = seed64("q3d-math");
    std::printf("q3d-math: %s: seed %llu (replay with Q3D_SEED=%llu)\n", what, static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed));
    return seed;
}

} // namespace q3d_test
