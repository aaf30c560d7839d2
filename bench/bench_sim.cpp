// bench/bench_sim.cpp - the host simulator's mesh path: loading (parse + fit + normals) and scene
// building (host-only work: how long q3d-sim takes to get a mesh ready), and the firmware frame: a
// simulator scene drawn through lib/ the way firmware draws it (240x240 RGB565 + 16-bit depth, one
// directional light, viewer at infinity, shininess 32), as a full frame and in 8- and 16-line bands.
//
//   Q3D_BENCH_ITERATIONS=2 valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*sim_frame*' \
//       build/release/bench/bench_sim --benchmark_filter='frame565/bunny/gouraud/full/'   # Ir / 2 per frame
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/load.hpp"
#include "render/draw_modes.hpp"
#include "render/scene_setup.hpp"
#include "scenes/assets.hpp"
#include "scenes/scenes.hpp"
#include "q3d/band.hpp"
#include "q3d/shade/select.hpp"

namespace {

using namespace q3d;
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

// The firmware frame's lib/ buffers: frame vertices per varying count and the band lists
// (band_frame.hpp), sized for one mesh and band height.
struct frame_memory {
    std::vector<frame_vertex<0>> v0;
    std::vector<frame_vertex<3>> v3;
    std::vector<frame_vertex<6>> v6;
    std::vector<std::uint16_t> bins;
    band_frame<0> b0;
    band_frame<3> b3;
    band_frame<6> b6;
    frame_memory(const mesh& m, int band_lines, int bands)
        : v0(m.vertex_count), v3(m.vertex_count), v6(m.vertex_count),
          bins(band_lines > 0 ? band_bin_entries(m.triangle_count, bands) : 0) {
        std::uint16_t* lists = bins.empty() ? nullptr : bins.data();
        b0 = {v0.data(), lists, band_lines, bands, bins.size()};
        b3 = {v3.data(), lists, band_lines, bands, bins.size()};
        b6 = {v6.data(), lists, band_lines, bands, bins.size()};
    }
    template <int NV>
    band_frame<NV>* get() {
        if constexpr (NV == 0) return &b0;
        else if constexpr (NV == 3) return &b3;
        else return &b6;
    }
};

// draw_mode (host_sim/render/draw_modes.hpp) with the frame buffers instead of clip_vertex caches.
template <class Target>
status draw_frame_mode(const scene_setup& s, const draw_config& cfg, shading_mode mode, Target& t, depth_buffer* d,
                       frame_memory& fm) {
    return shade::with_features(s.lt.features, [&](auto f) -> status {
        constexpr unsigned F = decltype(f)::value;
        constexpr int NV = shade::smooth_varyings<F>;
        switch (mode) {
        case shading_mode::flat: return shade::draw_flat<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, fm.get<0>());
        case shading_mode::gouraud: return shade::draw_gouraud<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, fm.get<3>());
        case shading_mode::phong: return shade::draw_phong<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, fm.get<NV>());
        default: return status::bad_argument;
        }
    });
}

// One frame: clear, draw (in bands of band_lines rows when > 0), through today's clip_vertex caches
// (fm == nullptr) or the frame buffers. Not inlined, so callgrind can collect exactly this function
// (--toggle-collect='*sim_frame*').
[[gnu::noinline]] status sim_frame(const scene_setup& s, shading_mode mode, int band_lines, std::vector<rgb565>& px,
                                   std::vector<std::uint16_t>& z, vertex_caches& vc, frame_memory* fm) {
    const int w = s.cfg.width, h = s.cfg.height;
    mode_params mp{};
    mp.mode = mode;
    const auto draw = [&](framebuffer<rgb565>& t, depth_buffer* d, const draw_config& cfg) {
        return fm != nullptr ? draw_frame_mode(s, cfg, mode, t, d, *fm) : draw_mode(s, cfg, mp, t, d, vc);
    };
    if (band_lines <= 0) {
        framebuffer<rgb565> fb(px.data(), w, h);
        depth_buffer depth(z.data(), w, h);
        for (int y = 0; y < h; ++y) fb.fill_span(0, y, w, rgb565{});
        depth.clear();
        return draw(fb, &depth, s.cfg);
    }
    return render_bands<rgb565>(
        w, h, band_lines, px.data(), z.data(),
        [&](framebuffer<rgb565>& b, depth_buffer* d) {
            for (int y = b.bounds().y0; y < b.bounds().y1; ++y) b.fill_span(0, y, w, rgb565{});
            draw_config cfg = s.cfg;
            cfg.raster.clip = b.bounds();
            return draw(b, d, cfg);
        },
        [](const framebuffer<rgb565>&) { return status::ok; });
}

void frame565(benchmark::State& state, const std::string& scene, shading_mode mode, int band_lines, bool cached) {
    host_mesh mesh;
    std::string err;
    scene_setup s;
    scene_params sp{};
    sp.point_light = false;
    if (!make_scene_mesh(scene, 1, mesh, err) || !make_scene_setup(mesh, sp, s, err)) {
        state.SkipWithError(err.c_str());
        return;
    }
    std::vector<rgb565> px(std::size_t(s.cfg.width) * std::size_t(s.cfg.height));
    std::vector<std::uint16_t> z(px.size());
    vertex_caches vc(s.mesh.vertex_count);
    const int bands = band_lines > 0 ? (s.cfg.height + band_lines - 1) / band_lines : 0;
    frame_memory fm(s.mesh, band_lines, bands);
    for (auto _ : state) {
        if (sim_frame(s, mode, band_lines, px, z, vc, cached ? nullptr : &fm) != status::ok)
            state.SkipWithError("draw failed");
        benchmark::DoNotOptimize(px.data());
    }
    // The geometry memory of this configuration (band.hpp's band_frame_bytes), for docs/performance.md.
    const int nv = mode == shading_mode::flat ? 0 : 3;
    state.counters["vertices"] = double(s.mesh.vertex_count);
    state.counters["triangles"] = double(s.mesh.triangle_count);
    state.counters["geometry_bytes"] =
        double(nv == 0 ? band_frame_bytes<0>(s.mesh.vertex_count, s.mesh.triangle_count, bands)
                       : band_frame_bytes<3>(s.mesh.vertex_count, s.mesh.triangle_count, bands));
}

// frame565/<scene>/<mode>/<full|H16|H8>: with the frame buffers (geometry once per frame);
// frame565_cache/...: today's clip_vertex caches (every band redoes the whole geometry).
const bool registered = [] {
    const char* fixed = std::getenv("Q3D_BENCH_ITERATIONS");
    const long iterations = fixed != nullptr ? std::strtol(fixed, nullptr, 10) : 0;
    const std::pair<const char*, shading_mode> modes[] = {{"flat", shading_mode::flat},
                                                          {"gouraud", shading_mode::gouraud},
                                                          {"phong", shading_mode::phong}};
    const std::pair<const char*, int> bands[] = {{"full", 0}, {"H16", 16}, {"H8", 8}};
    for (const bool cached : {false, true})
        for (const char* scene : {"bunny", "teapot"})
            for (const auto& m : modes)
                for (const auto& b : bands) {
                    const std::string name = std::string(cached ? "frame565_cache/" : "frame565/") + scene + "/" +
                                             m.first + "/" + b.first;
                    auto* r = benchmark::RegisterBenchmark(
                        name.c_str(), [scene = std::string(scene), mode = m.second, lines = b.second,
                                       cached](benchmark::State& st) { frame565(st, scene, mode, lines, cached); });
                    if (iterations > 0) r->Iterations(iterations);
                    r->Unit(benchmark::kMillisecond);
                }
    return true;
}();

} // namespace

BENCHMARK_MAIN();
