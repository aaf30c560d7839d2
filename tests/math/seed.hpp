// tests/math/seed.hpp - the seed of the random sweeps: printed, replayable with env Q3D_SEED.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace q3d_test {

// Q3D_SEED=<decimal> replays a run; otherwise a fresh seed from std::random_device. Printed each call
// so that every sweep's output names the seed that produced it.
inline std::uint64_t sweep_seed(const char* what) {
    static const std::uint64_t seed = []() -> std::uint64_t {
        if (const char* env = std::getenv("Q3D_SEED")) return std::strtoull(env, nullptr, 10);
        std::random_device rd;
        return (std::uint64_t(rd()) << 32) ^ rd();
    }();
    std::printf("q3d-math: %s: seed %llu (replay with Q3D_SEED=%llu)\n", what, static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed));
    return seed;
}

} // namespace q3d_test
