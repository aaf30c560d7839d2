// bench_raster: pixels/s and triangles/s of rasterize_triangle + solid_shader for small (~10 px),
// medium (~1000 px) and large (~50k px) triangles, without and with depth, into RGB565 and RGB888
// framebuffers. Each iteration draws a batch of 64 pre-built triangles (sub_bits 4, no clipping).
//
// bands/240x240/H*: a whole 240x240 frame (256 triangles, depth) rendered in bands of H lines.
//
// Fixed iteration counts for callgrind: Q3D_BENCH_ITERS=N runs every benchmark exactly N times; the
// batch is drawn in raster_batch (never inlined), so
//   valgrind --tool=callgrind --toggle-collect='*raster_batch*' ./bench_raster --benchmark_filter=...
// counts only the rasterizer and shader; divide Ir by iterations * the `px/batch` counter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "q3d/band.hpp"
#include "q3d/depth.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/solid_shader.hpp"

namespace {

constexpr int fb_size = 480;  // square target: a 50k-pixel triangle fits whole
constexpr int batch = 64;
constexpr int sub_bits = 4;

using vtx = q3d::screen_vertex<0>;

struct tri {
    vtx v[3];
};

// Near-equilateral triangles of about `area` pixels, random rotation and position, counter-clockwise
// on the glass (front-facing).
std::vector<tri> make_batch(double area, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0, 6.283185307179586), unit(0, 1);
    const double r = std::sqrt(4 * area / (3 * std::sqrt(3.0)));
    std::vector<tri> out;
    for (int i = 0; i < batch; ++i) {
        const double a0 = angle(rng);
        const double cx = r + 1 + unit(rng) * (fb_size - 2 * r - 2), cy = r + 1 + unit(rng) * (fb_size - 2 * r - 2);
        tri t{};
        for (int k = 0; k < 3; ++k) {
            const double a = a0 - k * 2.0943951023931953;  // decreasing angle: CCW on the y-down glass
            t.v[k].x = static_cast<std::int32_t>(std::lround((cx + r * std::cos(a)) * (1 << sub_bits)));
            t.v[k].y = static_cast<std::int32_t>(std::lround((cy + r * std::sin(a)) * (1 << sub_bits)));
        }
        out.push_back(t);
    }
    return out;
}

q3d::raster_config config() {
    q3d::raster_config cfg;
    cfg.sub_bits = sub_bits;
    cfg.clip = q3d::rect{0, 0, fb_size, fb_size};
    cfg.cull = q3d::cull_mode::back;
    return cfg;
}

long pixels_of(const std::vector<tri>& tris) {
    long n = 0;
    for (const tri& t : tris)
        (void)q3d::rasterize_triangle(t.v[0], t.v[1], t.v[2], config(), [&](const q3d::span<0>& s) { n += s.x1 - s.x0; });
    return n;
}

template <class Shader>
[[gnu::noinline]] void raster_batch(const std::vector<tri>& tris, const q3d::raster_config& cfg, Shader& sh) {
    for (const tri& t : tris) benchmark::DoNotOptimize(q3d::rasterize_triangle(t.v[0], t.v[1], t.v[2], cfg, sh));
}

template <class Format, bool Depth>
void bm_solid(benchmark::State& state, double area) {
    std::vector<tri> tris = make_batch(area, 1234);
    const long px = pixels_of(tris);
    std::vector<Format> pixels(fb_size * fb_size);
    std::vector<std::uint16_t> zbuf(fb_size * fb_size);
    q3d::framebuffer<Format> fb(pixels.data(), fb_size, fb_size);
    q3d::depth_buffer db(zbuf.data(), fb_size, fb_size);
    const q3d::raster_config cfg = config();
    const Format color = Format::from_rgb8(200, 120, 40);
    long pass = 0;
    for (auto _ : state) {
        if constexpr (Depth) {
            // Every triangle nearer than all before it (64000 down to 0 over 1000 passes): all pass.
            const long epoch = pass % 1000;
            if (epoch == 0) db.clear();
            for (int i = 0; i < batch; ++i)
                for (vtx& v : tris[static_cast<size_t>(i)].v) v.z = static_cast<std::uint16_t>(64000 - epoch * 64 - i);
            q3d::solid_shader<q3d::framebuffer<Format>, q3d::depth_buffer> sh(fb, db, color);
            raster_batch(tris, cfg, sh);
        } else {
            q3d::solid_shader<q3d::framebuffer<Format>> sh(fb, color);
            raster_batch(tris, cfg, sh);
        }
        ++pass;
        benchmark::ClobberMemory();
    }
    state.counters["pixels/s"] = benchmark::Counter(double(px) * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["tris/s"] =
        benchmark::Counter(double(batch) * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["px/batch"] = double(px);
}

// A 240x240 frame of 256 ~200-pixel triangles with depth, rendered in bands of `lines` rows: the
// cost of re-running triangle setup per band (every band sees every triangle; setup rejects the
// ones outside it after the row range test).
void bm_bands(benchmark::State& state, int lines) {
    constexpr int w = 240;
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(0, w), ang(0, 6.283185307179586);
    std::vector<tri> scene;
    for (int i = 0; i < 256; ++i) {
        const double cx = pos(rng), cy = pos(rng), a0 = ang(rng), r = 12;
        tri t{};
        for (int k = 0; k < 3; ++k) {
            const double a = a0 - k * 2.0943951023931953;
            t.v[k].x = static_cast<std::int32_t>(std::lround((cx + r * std::cos(a)) * (1 << sub_bits)));
            t.v[k].y = static_cast<std::int32_t>(std::lround((cy + r * std::sin(a)) * (1 << sub_bits)));
            t.v[k].z = static_cast<std::uint16_t>(rng() & 0xFFFF);
        }
        scene.push_back(t);
    }
    std::vector<q3d::rgb565> band(static_cast<size_t>(w * lines));
    std::vector<std::uint16_t> zband(static_cast<size_t>(w * lines));
    const q3d::rgb565 color = q3d::rgb565::from_rgb8(40, 200, 90);
    for (auto _ : state) {
        const q3d::status st = q3d::render_bands(
            w, w, lines, band.data(), zband.data(),
            [&](q3d::framebuffer<q3d::rgb565>& fb, q3d::depth_buffer* db) {
                q3d::raster_config cfg = config();
                cfg.clip = fb.bounds();
                q3d::solid_shader<q3d::framebuffer<q3d::rgb565>, q3d::depth_buffer> sh(fb, *db, color);
                raster_batch(scene, cfg, sh);
                return q3d::status::ok;
            },
            [](const q3d::framebuffer<q3d::rgb565>& fb) {
                benchmark::DoNotOptimize(fb.data());
                return q3d::status::ok;
            });
        benchmark::DoNotOptimize(st);
    }
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

template <class Format, bool Depth>
void register_one(const char* format, long iters) {
    const struct {
        const char* name;
        double area;
    } sizes[] = {{"small10", 10}, {"medium1000", 1000}, {"large50k", 50000}};
    for (const auto& s : sizes) {
        const std::string name = std::string("solid/") + format + (Depth ? "/depth/" : "/nodepth/") + s.name;
        const double area = s.area;
        auto* b = benchmark::RegisterBenchmark(name.c_str(), [area](benchmark::State& st) { bm_solid<Format, Depth>(st, area); });
        if (iters > 0) b->Iterations(iters);
    }
}

} // namespace

int main(int argc, char** argv) {
    const char* env = std::getenv("Q3D_BENCH_ITERS");
    const long iters = env != nullptr ? std::strtol(env, nullptr, 10) : 0;
    register_one<q3d::rgb565, false>("rgb565", iters);
    register_one<q3d::rgb565, true>("rgb565", iters);
    register_one<q3d::rgb888, false>("rgb888", iters);
    register_one<q3d::rgb888, true>("rgb888", iters);
    for (int lines : {1, 8, 16, 240}) {
        auto* b = benchmark::RegisterBenchmark(("bands/240x240/H" + std::to_string(lines)).c_str(),
                                               [lines](benchmark::State& st) { bm_bands(st, lines); });
        if (iters > 0) b->Iterations(iters);
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
