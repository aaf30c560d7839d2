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

// A random lighting for the bound tests: 1-3 lights (directional from any side; with `points`, half
// of them point lights 0.4-5.4 units away), a local viewer when `local`, bright (saturating) or dark
// colours, shininess n, 10-bit or the recommended specular table.
struct random_scene {
    q3d::shade::light_set<4> ls;
    q3d::shade::material mat;
    q3d::shade::lighting<4> lt;
    std::vector<std::uint16_t> storage;
    q3d::shade::specular_table spec;
};

template <class Rng>
void make_random_scene(Rng& rng, int n, bool local, random_scene& sc, bool points = true) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> g(0.0, 1.0);
    auto colour = [&] {
        const bool bright = u(rng) < 0.5;
        auto c = [&] { return static_cast<std::uint8_t>(bright ? 160 + u(rng) * 95.9 : u(rng) * 255.9); };
        return q3d::rgb8{c(), c(), c()};
    };
    const int lights = 1 + static_cast<int>(u(rng) * 3);
    for (int i = 0; i < lights; ++i) {
        q3d::shade::light l;
        l.color = colour();
        if (!points || u(rng) < 0.5) {
            l.vector = v16(g(rng), g(rng), g(rng) + 0.3);
        } else {
            l.kind = q3d::shade::light_kind::point;
            const double d = 0.4 + u(rng) * 5.0;
            double dir[3] = {g(rng), g(rng), g(rng) + 0.5};
            const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]) + 1e-9;
            l.vector = v16(dir[0] / len * d, dir[1] / len * d, -3.0 + dir[2] / len * d);
        }
        (void)sc.ls.add(l);
    }
    sc.ls.viewer = local ? q3d::shade::viewer_kind::local : q3d::shade::viewer_kind::infinite;
    sc.mat.ambient = {static_cast<std::uint8_t>(u(rng) * 120), static_cast<std::uint8_t>(u(rng) * 120),
                      static_cast<std::uint8_t>(u(rng) * 120)};
    sc.mat.diffuse = colour();
    sc.mat.specular = colour();
    sc.mat.shininess = n;
    if (q3d::shade::prepare(sc.ls, sc.mat, 12, sc.lt) != q3d::status::ok) std::abort();
    const int bits = u(rng) < 0.3 ? 10 : q3d::shade::recommended_specular_bits(n);
    sc.storage.assign(q3d::shade::specular_table::entries_for(bits), 0);
    if (q3d::shade::prepare_specular(sc.spec, sc.storage.data(), sc.storage.size(), bits, n) != q3d::status::ok) std::abort();
}

} // namespace shade_test
