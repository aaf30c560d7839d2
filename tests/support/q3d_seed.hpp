// tests/support/q3d_seed.hpp - the seed of every random sweep in the suite. The main test run is pinned:
// without an environment variable each sweep uses the fixed default_seed, so every CI run tests the same
// inputs. Q3D_SEED=<n> replays a run; Q3D_FRESH_SEEDS=1 draws a fresh seed from std::random_device (the
// separate CI step "sweeps with fresh seeds" does that). The seed is printed on every call, so a failing
// sweep's output always names the value that replays it.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace q3d_test {

inline constexpr std::uint64_t default_seed = 20261216;

inline std::uint64_t seed64(const char* what) {
    std::uint64_t s = default_seed;
    const char* env = std::getenv("Q3D_SEED");
    const char* fresh = std::getenv("Q3D_FRESH_SEEDS");
    if (env != nullptr && *env != '\0') {
        s = std::strtoull(env, nullptr, 0);
    } else if (fresh != nullptr && *fresh != '\0' && *fresh != '0') {
        std::random_device rd;
        s = (std::uint64_t(rd()) << 32) ^ rd();
    }
    std::printf("%s: seed %llu (replay with Q3D_SEED=%llu)\n", what, static_cast<unsigned long long>(s),
                static_cast<unsigned long long>(s));
    return s;
}

inline std::uint32_t seed(const char* what) { return static_cast<std::uint32_t>(seed64(what)); }

} // namespace q3d_test
