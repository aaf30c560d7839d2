// tests/shade/shade_test_util.hpp - helpers shared by the shading tests.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "q3d/shade/all.hpp"
#include "q3d_seed.hpp"

namespace shade_test {

// The sweep seed, by the suite's rule (tests/support/q3d_seed.hpp): Q3D_SEED replays, Q3D_FRESH_SEEDS=1
// draws a fresh one (CI's fresh-seed step); otherwise these sweeps' own pinned default. Printed.
inline std::uint32_t seed(const char* what) {
    const char* env = std::getenv("Q3D_SEED");
    const char* fresh = std::getenv("Q3D_FRESH_SEEDS");
    const bool chosen = (env != nullptr && *env != '\0') || (fresh != nullptr && *fresh != '\0' && *fresh != '0');
    if (chosen) return q3d_test::seed(what);
    const std::uint32_t s = 20261214u;
    std::printf("%s: seed %u (replay with Q3D_SEED=%u)\n", what, s, s);
    return s;
}

inline q3d::vec3_n n14(int x, int y, int z) {
    return {q3d::q2_14::from_raw(static_cast<std::int16_t>(x)), q3d::q2_14::from_raw(static_cast<std::int16_t>(y)),
            q3d::q2_14::from_raw(static_cast<std::int16_t>(z))};
}

inline q3d::vec3_16 v16(double x, double y, double z) {
    auto c = [](double a) { return q3d::q16_16::from_raw(static_cast<std::int32_t>(std::lround(a * 65536.0))); };
    return {c(x), c(y), c(z)};
}

// A span target that records the pixels of one row.
struct row_target {
    using pixel_type = q3d::rgb888;
    std::vector<q3d::rgb888> px;
    int y = 0;
    explicit row_target(int w, int row = 0) : px(static_cast<std::size_t>(w), q3d::rgb888{1, 2, 3}), y(row) {}
    q3d::rect bounds() const { return {0, y, static_cast<int>(px.size()), y + 1}; }
    void write_span(int x, int, int n, const q3d::rgb888* p) {
        for (int i = 0; i < n; ++i) px[static_cast<std::size_t>(x + i)] = p[i];
    }
    void fill_span(int x, int, int n, q3d::rgb888 c) {
        for (int i = 0; i < n; ++i) px[static_cast<std::size_t>(x + i)] = c;
    }
};

} // namespace shade_test
