// tests/support/q3d_seed.hpp - the seed of every random sweep in the suite. Q3D_SEED=<n> in the
// environment replays a run; otherwise a fresh seed from std::random_device. The seed is printed on
// every call, so a failing sweep's output always names the value that replays it.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace q3d_test {

inline std::uint64_t seed64(const char* what) {
    std::uint64_t s = 0;
    if (const char* env = std::getenv("Q3D_SEED"); env != nullptr && *env != '\0') {
        s = std::strtoull(env, nullptr, 0);
    } else {
        std::random_device rd;
        s = rd();
    }
    std::printf("%s: seed %llu (replay with Q3D_SEED=%llu)\n", what, static_cast<unsigned long long>(s),
                static_cast<unsigned long long>(s));
    return s;
}

inline std::uint32_t seed(const char* what) { return static_cast<std::uint32_t>(seed64(what)); }

} // namespace q3d_test
