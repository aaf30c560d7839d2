// The seed of a random sweep: Q3D_SEED from the environment replays a run, else a fresh one. Printed
// either way, so a failure can be replayed with Q3D_SEED=<printed value>.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace geo_test {

inline std::uint32_t seed(const char* what) {
    std::uint32_t s = 0;
    if (const char* env = std::getenv("Q3D_SEED"); env != nullptr && *env != '\0') {
        s = static_cast<std::uint32_t>(std::strtoul(env, nullptr, 0));
    } else {
        s = std::random_device{}();
    }
    std::printf("%s: seed %u (replay with Q3D_SEED=%u)\n", what, s, s);
    return s;
}

} // namespace geo_test
