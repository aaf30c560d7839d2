// Geometry stage figures: vertex transform, clipping, the draw loop with and without a vertex cache,
// vertex normals, per-draw matrix setup. A trivial span sink (it only counts pixels) isolates the
// geometry cost from shading. Build Release: -DQ3D_BUILD_BENCH=ON, then ./bench_geometry.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "q3d/q3d.hpp"

using namespace q3d;

namespace {

constexpr int W = 240, H = 240;

struct sphere_mesh {
    std::vector<std::int16_t> pos;
    std::vector<std::uint16_t> idx;
    mesh m{};
    sphere_mesh(int rings, int segments) {
        const double pi = 3.14159265358979323846;
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j < segments; ++j) {
                const double th = pi * i / rings, ph = 2 * pi * j / segments;
                pos.push_back(static_cast<std::int16_t>(std::lround(16000 * std::sin(th) * std::cos(ph))));
                pos.push_back(static_cast<std::int16_t>(std::lround(16000 * std::sin(th) * std::sin(ph))));
                pos.push_back(static_cast<std::int16_t>(std::lround(16000 * std::cos(th))));
            }
        auto at = [&](int i, int j) { return static_cast<std::uint16_t>(i * segments + (j % segments)); };
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segments; ++j)
                idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        m.positions = pos.data();
        m.indices = idx.data();
        m.vertex_count = static_cast<std::uint32_t>(pos.size() / 3);
        m.triangle_count = static_cast<std::uint32_t>(idx.size() / 3);
    }
};

struct pixel_counter {
    long pixels = 0;
    void operator()(const span<2>& s) { pixels += s.x1 - s.x0; }
};

draw_transform camera(const mesh& m, double distance) {
    mat4 view{}, proj{};
    (void)look_at({q16_16::from_int(0), q16_16::ratio(1, 2), q16_16::from_raw(static_cast<std::int32_t>(distance * 65536))},
                  {q16_16::from_int(0), q16_16::from_int(0), q16_16::from_int(0)},
                  {q16_16::from_int(0), q16_16::one(), q16_16::from_int(0)}, view);
    (void)perspective(degrees(60), q16_16::one(), q16_16::ratio(1, 10), q16_16::from_int(100), proj);
    return make_transform(m, identity4(), view, proj);
}

draw_config config() {
    draw_config cfg{};
    cfg.raster.clip = rect{0, 0, W, H};
    cfg.width = W;
    cfg.height = H;
    return cfg;
}

// One draw of the sphere; kept out of line so callgrind can count it alone
// (valgrind --tool=callgrind --toggle-collect='*draw_once*').
[[gnu::noinline]] long draw_once(const sphere_mesh& s, const draw_transform& xf, clip_vertex<2>* cache) {
    pixel_counter sink;
    const status st = draw_indexed<2>(
        s.m, config(),
        [&](std::uint32_t i) {
            clip_vertex<2> v{};
            v.pos = transform_vertex(xf.mvp, s.m, i);
            v.v[0] = s.pos[3 * i];
            v.v[1] = s.pos[3 * i + 1];
            return v;
        },
        accept_all{}, sink, cache);
    return st == status::ok ? sink.pixels : -1;
}

// distance 3: the sphere (radius ~1) in front; 1.05: the near plane (0.1) cuts its cap (clipping path).
void run_draw(benchmark::State& state, double distance, bool cached) {
    const sphere_mesh s(24, 48);
    const draw_transform xf = camera(s.m, distance);
    std::vector<clip_vertex<2>> cache(s.m.vertex_count);
    long pixels = 0;
    for (auto _ : state) {
        const long n = draw_once(s, xf, cached ? cache.data() : nullptr);
        benchmark::DoNotOptimize(n);
        pixels += n;
    }
    state.counters["triangles/s"] = benchmark::Counter(double(s.m.triangle_count) * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["px/frame"] = double(pixels) / double(state.iterations());
}

void BM_DrawSphereInFront(benchmark::State& state) { run_draw(state, 3.0, false); }
void BM_DrawSphereInFrontCached(benchmark::State& state) { run_draw(state, 3.0, true); }
void BM_DrawSphereNearClipped(benchmark::State& state) { run_draw(state, 1.05, false); }
void BM_DrawSphereNearClippedCached(benchmark::State& state) { run_draw(state, 1.05, true); }

void BM_TransformVertex(benchmark::State& state) {
    const sphere_mesh s(24, 48);
    const draw_transform xf = camera(s.m, 3.0);
    for (auto _ : state)
        for (std::uint32_t i = 0; i < s.m.vertex_count; ++i) benchmark::DoNotOptimize(transform_vertex(xf.mvp, s.m, i));
    state.counters["vertices/s"] = benchmark::Counter(double(s.m.vertex_count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ClipTriangleThroughNearPlane(benchmark::State& state) {
    viewport vp{0, 0, W, H};
    guard_band g{};
    (void)make_guard_band(4, vp, g);
    const clip_planes planes = view_volume_planes(vp, g);
    std::mt19937 rng(1);
    std::uniform_int_distribution<std::int32_t> c(-5 * 65536, 5 * 65536);
    std::vector<clip_vertex<2>> v(3 * 1024);
    for (auto& x : v) x.pos = {q16_16::from_raw(c(rng)), q16_16::from_raw(c(rng)), q16_16::from_raw(c(rng)), q16_16::from_raw(c(rng) / 2 + 6 * 65536)};
    clip_vertex<2> out[max_clip_capacity];
    for (auto _ : state)
        for (size_t t = 0; t < 1024; ++t) {
            const unsigned m = outcode(planes, v[3 * t].pos) | outcode(planes, v[3 * t + 1].pos) | outcode(planes, v[3 * t + 2].pos);
            benchmark::DoNotOptimize(clip_triangle(v[3 * t], v[3 * t + 1], v[3 * t + 2], planes, m, out));
        }
    state.counters["triangles/s"] = benchmark::Counter(1024.0 * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_VertexNormals(benchmark::State& state) {
    const sphere_mesh s(24, 48);
    std::vector<std::int16_t> out(s.pos.size());
    std::vector<std::int64_t> scratch(s.pos.size());
    const bool with_scratch = state.range(0) != 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(compute_vertex_normals(s.m, out.data(), with_scratch ? scratch.data() : nullptr));
    state.counters["vertices/s"] = benchmark::Counter(double(s.m.vertex_count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DrawSetup(benchmark::State& state) {
    const sphere_mesh s(2, 3);
    for (auto _ : state) benchmark::DoNotOptimize(camera(s.m, 3.0));
}

} // namespace

BENCHMARK(BM_TransformVertex);
BENCHMARK(BM_ClipTriangleThroughNearPlane);
BENCHMARK(BM_DrawSphereInFront);
BENCHMARK(BM_DrawSphereInFrontCached);
BENCHMARK(BM_DrawSphereNearClipped);
BENCHMARK(BM_DrawSphereNearClippedCached);
BENCHMARK(BM_VertexNormals)->Arg(0)->Arg(1);
BENCHMARK(BM_DrawSetup);
BENCHMARK_MAIN();
