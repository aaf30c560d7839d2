// bench/bench_scene.cpp - the front door's cost (q3d/scene.hpp): the bunny 240x240 RGB565 + depth in
// gouraud, the m0-bench scene (bench/m0/bench_scene.hpp), drawn three ways with the same pixels:
//   scene/memory   q3d::draw(scene, ...) with scene_memory (the fast path)
//   scene/none     q3d::draw(scene, ...) without memory (the vertex stage at every triangle corner)
//   shade/memory   shade::draw_gouraud<F>(...) with the same frame_vertex memory, no scene
// and in 16-line bands through q3d::draw_bands (bands16/memory, bands16/none).
// Instructions per frame (deterministic; Q3D_BENCH_ITERATIONS=N fixes the iteration count, divide by N):
//   Q3D_BENCH_ITERATIONS=4 valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*bench_frame*' \
//       build/release/bench/bench_scene --benchmark_filter='scene/memory'
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "m0/bench_scene.hpp"
#include "q3d/scene.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d;

enum class path { scene_memory, scene_none, shade_memory };

struct rig {
    sim::host_mesh mesh;
    m0bench::bench_scene sc;
    std::vector<std::uint32_t> vertex_ram;
    std::vector<std::uint16_t> bins;
    std::vector<rgb565> px = std::vector<rgb565>(240 * 240);
    std::vector<std::uint16_t> z = std::vector<std::uint16_t>(240 * 240);
    explicit rig(bool memory) {
        std::string err;
        if (!sim::make_scene_mesh("bunny", 1, mesh, err) || m0bench::make_scene(mesh.view(), sc) != status::ok)
            std::abort();
        sc.mode = shading::gouraud;
        vertex_ram.resize(scene_vertex_bytes(sc.model.vertex_count, shading::gouraud) / 4);
        bins.resize(scene_bin_entries(sc.model.triangle_count, 240, 16));
        if (memory) sc.memory = {vertex_ram.data(), vertex_ram.size() * 4, bins.data(), bins.size()};
    }
};

// One frame: clear, draw. Not inlined, so callgrind can collect exactly this function.
[[gnu::noinline]] status bench_frame(rig& r, path p) {
    framebuffer<rgb565> fb(r.px.data(), 240, 240);
    depth_buffer depth(r.z.data(), 240, 240);
    clear(fb, rgb565{});
    depth.clear();
    if (p != path::shade_memory) return draw(r.sc, fb, &depth);
    auto* vertices = reinterpret_cast<frame_vertex<shade::gouraud_varyings>*>(r.vertex_ram.data());
    return shade::draw_gouraud<m0bench::scene_features>(r.sc.model, r.sc.st, r.sc.cfg, r.sc.lt, r.sc.spec, fb, &depth,
                                                         vertices);
}

[[gnu::noinline]] status bench_frame_bands(rig& r, int lines) {
    return draw_bands(r.sc, r.px.data(), r.z.data(), lines, [](const framebuffer<rgb565>&) { return status::ok; });
}

void frame(benchmark::State& st, path p) {
    rig r(p != path::scene_none);
    for (auto _ : st)
        if (bench_frame(r, p) != status::ok) st.SkipWithError("draw failed");
}

void bands(benchmark::State& st, bool memory) {
    rig r(memory);
    for (auto _ : st)
        if (bench_frame_bands(r, 16) != status::ok) st.SkipWithError("draw failed");
}

const bool registered = [] {
    const char* fixed = std::getenv("Q3D_BENCH_ITERATIONS");
    const long iterations = fixed != nullptr ? std::strtol(fixed, nullptr, 10) : 0;
    const auto add = [&](const char* name, auto fn) {
        auto* b = benchmark::RegisterBenchmark(name, fn);
        if (iterations > 0) b->Iterations(iterations);
        b->Unit(benchmark::kMillisecond);
    };
    add("scene/memory/bunny/gouraud", [](benchmark::State& st) { frame(st, path::scene_memory); });
    add("scene/none/bunny/gouraud", [](benchmark::State& st) { frame(st, path::scene_none); });
    add("shade/memory/bunny/gouraud", [](benchmark::State& st) { frame(st, path::shade_memory); });
    add("bands16/memory/bunny/gouraud", [](benchmark::State& st) { bands(st, true); });
    add("bands16/none/bunny/gouraud", [](benchmark::State& st) { bands(st, false); });
    return true;
}();

} // namespace

BENCHMARK_MAIN();
