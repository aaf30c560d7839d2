// bench/bench_shade.cpp - frame times of the shading modes, and the span kernels alone.
//
//   bench_shade --benchmark_filter=frame/teapot      whole frames (clear + draw), 240x240 RGB888 + depth
//   bench_shade --benchmark_filter=span              one 240-pixel span per kernel (per-pixel cost)
// Frames use the standard scene of host_sim/render/scene_setup.hpp (one directional + one point light,
// shininess 32, viewer at infinity; dirframe/: the directional light only; localframe/: that light
// with a local viewer; fillframe/: that light and the two fill lights, directional) through the same
// draw_mode() that render() and tradeoff use.
// For figures that do not depend on the machine's load, count instructions with callgrind:
//   valgrind --tool=callgrind bench_shade --benchmark_filter='frame/teapot/gouraud' --benchmark_min_time=0.01s
// or, per draw exactly (Q3D_BENCH_ITERATIONS=N fixes the frame benchmarks' iteration count; divide
// the collected Ir by N):
//   Q3D_BENCH_ITERATIONS=4 valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*draw_mode*' \
//       bench_shade --benchmark_filter='frame/teapot/phong$'
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/shade/draw.hpp"
#include "render/draw_modes.hpp"
#include "render/scene_setup.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d;
using namespace q3d::sim;

struct bench_mode {
    const char* name;
    mode_params params;
};

std::vector<bench_mode> modes() {
    auto mk = [](shading_mode m, int k, std::uint32_t budget) {
        mode_params p;
        p.mode = m;
        p.k = k;
        p.budget_q8 = budget;
        return p;
    };
    return {{"flat", mk(shading_mode::flat, 0, 0)},        {"gouraud", mk(shading_mode::gouraud, 0, 0)},
            {"phong", mk(shading_mode::phong, 0, 0)},      {"combined1", mk(shading_mode::combined, 1, 0)},
            {"combined3", mk(shading_mode::combined, 3, 0)}, {"combined6", mk(shading_mode::combined, 6, 0)},
            {"adaptive1", mk(shading_mode::adaptive, 0, 256)}, {"adaptive4", mk(shading_mode::adaptive, 0, 1024)},
            {"adaptive8", mk(shading_mode::adaptive, 0, 2048)}};
}

void frame(benchmark::State& state, const std::string& scene, mode_params mp, const scene_params& sp) {
    host_mesh mesh;
    std::string err;
    scene_setup s;
    if (!make_scene_mesh(scene, 1, mesh, err) || !make_scene_setup(mesh, sp, s, err)) {
        state.SkipWithError(err.c_str());
        return;
    }
    const int w = s.cfg.width, h = s.cfg.height;
    std::vector<rgb888> px(std::size_t(w) * std::size_t(h));
    std::vector<std::uint16_t> z(px.size());
    framebuffer<rgb888> fb(px.data(), w, h);
    depth_buffer depth(z.data(), w, h);
    vertex_caches vc(s.mesh.vertex_count);
    for (auto _ : state) {
        for (int y = 0; y < h; ++y) fb.fill_span(0, y, w, rgb888{0, 0, 0});
        depth.clear();
        if (draw_mode(s, s.cfg, mp, fb, &depth, vc) != status::ok) state.SkipWithError("draw failed");
        benchmark::DoNotOptimize(px.data());
    }
}

// One 240-pixel span across a sphere-like normal ramp, no depth, directional light + point light.
template <class Shader>
void span_bench(benchmark::State& state, Shader& sh) {
    span<6> s{};
    s.y = 0;
    s.x0 = 0;
    s.x1 = 240;
    const std::int32_t n0[3] = {-12000, 3000, 10000}, n1[3] = {12000, 3000, 10000};
    for (int c = 0; c < 3; ++c) {
        s.v[c] = n0[c] * 65536;
        s.dv[c] = (n1[c] - n0[c]) * 65536 / 239;
    }
    s.v[3] = -4096 * 65536;
    s.dv[3] = 8192 * 65536 / 239;
    s.v[4] = 0;
    s.v[5] = -3 * 4096 * 65536;
    for (auto _ : state) {
        sh(s);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * 240);
}

struct span_fixture {
    host_mesh mesh;
    scene_setup s;
    std::vector<rgb888> px = std::vector<rgb888>(240);
    framebuffer<rgb888> fb{px.data(), 240, 1};
    span_fixture() {
        std::string err;
        (void)make_scene_mesh("sphere", 1, mesh, err);
        (void)make_scene_setup(mesh, scene_params{}, s, err);
    }
};

constexpr unsigned feats = shade::feature_specular | shade::feature_point_lights;

void span_phong(benchmark::State& st) {
    span_fixture f;
    shade::phong_shader<framebuffer<rgb888>, no_depth, feats, scene_max_lights> sh(f.fb, nullptr, f.s.lt, f.s.spec);
    span_bench(st, sh);
}

template <shade::partial_segment P>
void span_combined(benchmark::State& st) {
    span_fixture f;
    shade::combined_shader<framebuffer<rgb888>, no_depth, feats, scene_max_lights, P> sh(
        f.fb, nullptr, f.s.lt, f.s.spec, static_cast<int>(st.range(0)));
    span_bench(st, sh);
}

void span_gouraud(benchmark::State& st) {
    span_fixture f;
    shade::gouraud_shader<framebuffer<rgb888>, no_depth> sh(f.fb, nullptr);
    span<3> s{};
    s.x1 = 240;
    s.v[0] = 1000 << 16;
    s.dv[0] = 100 << 16;
    for (auto _ : st) {
        sh(s);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(st.iterations() * 240);
}

BENCHMARK(span_phong);
BENCHMARK(span_gouraud);
BENCHMARK_TEMPLATE(span_combined, shade::partial_segment::reciprocal)->DenseRange(0, 6);
BENCHMARK_TEMPLATE(span_combined, shade::partial_segment::extrapolate)->DenseRange(0, 6);

const bool registered = [] {
    const char* fixed = std::getenv("Q3D_BENCH_ITERATIONS");
    const long iterations = fixed != nullptr ? std::strtol(fixed, nullptr, 10) : 0;
    // frame/: the standard scene (directional + point light); dirframe/: one directional light only
    // (adaptive's accuracy targets' scene, where its level (a) applies).
    // localframe/: the directional light with a local viewer (V and H per evaluated point).
    scene_params dir_only;
    dir_only.point_light = false;
    scene_params local = dir_only;
    local.local_viewer = true;
    // fillframe/: three directional lights (adaptive's 3x3 diffuse form, linear_diffuse.hpp).
    scene_params fill = dir_only;
    fill.fill_lights = max_fill_lights;
    for (const auto& [family, sp] : {std::pair{"frame/", scene_params{}}, std::pair{"dirframe/", dir_only},
                                     std::pair{"localframe/", local}, std::pair{"fillframe/", fill}})
        for (const char* scene : {"sphere", "torus", "teapot", "bunny"})
            for (const bench_mode& m : modes()) {
                auto* b = benchmark::RegisterBenchmark((std::string(family) + scene + "/" + m.name).c_str(),
                                                       [scene = std::string(scene), mp = m.params, sp = sp](benchmark::State& st) {
                                                           frame(st, scene, mp, sp);
                                                       });
                if (iterations > 0) b->Iterations(iterations);
                b->Unit(benchmark::kMillisecond);
            }
    return true;
}();

} // namespace

BENCHMARK_MAIN();
