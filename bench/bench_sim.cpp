// bench/bench_sim.cpp - the host simulator's mesh path: loading (parse + fit + normals) and scene
// building. Host-only work: these figures say how long q3d-sim takes to get a mesh ready, not how fast
// firmware draws it (see bench_raster / bench_shade for that).
#include <benchmark/benchmark.h>

#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/load.hpp"
#include "scenes/assets.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

std::string_view bunny_text() {
    return {reinterpret_cast<const char*>(assets::bunny_obj), assets::bunny_obj_size};
}

// The teapot as a binary STL (each triangle's corners stored separately, as STL does).
std::string teapot_stl() {
    host_mesh m;
    std::string err;
    make_scene_mesh("teapot", 1, m, err);
    std::string s(80, ' ');
    const auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    const auto f32 = [&](float f) {
        std::uint32_t u = 0;
        std::memcpy(&u, &f, 4);
        u32(u);
    };
    u32(static_cast<std::uint32_t>(m.indices.size() / 3));
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) f32(0);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) f32(m.positions[m.indices[t + std::size_t(c)] * 3u + std::size_t(k)] / 16384.0f);
        s.append(2, '\0');
    }
    return s;
}

void BM_load_bunny_obj(benchmark::State& state) {
    const std::string_view text = bunny_text();
    for (auto _ : state) {
        host_mesh m;
        std::vector<std::string> w;
        std::string err;
        benchmark::DoNotOptimize(load_mesh_data(text, mesh_format::obj, "bunny.obj", m, w, err));
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_load_bunny_obj);

void BM_load_teapot_binary_stl(benchmark::State& state) {
    const std::string data = teapot_stl();
    for (auto _ : state) {
        host_mesh m;
        std::vector<std::string> w;
        std::string err;
        benchmark::DoNotOptimize(load_mesh_data(data, mesh_format::stl, "teapot.stl", m, w, err));
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(data.size()));
}
BENCHMARK(BM_load_teapot_binary_stl);

void BM_scene(benchmark::State& state, const char* name) {
    for (auto _ : state) {
        host_mesh m;
        std::string err;
        benchmark::DoNotOptimize(make_scene_mesh(name, 1, m, err));
    }
}
BENCHMARK_CAPTURE(BM_scene, teapot, "teapot");
BENCHMARK_CAPTURE(BM_scene, sphere, "sphere");
BENCHMARK_CAPTURE(BM_scene, fan, "fan");

} // namespace

BENCHMARK_MAIN();
