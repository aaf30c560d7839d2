// bench/bench_panel.cpp - the CPU side of sending frames: driver overhead, format conversion, and what
// each partial-update strategy costs to decide what changed (the wire side is counted in bytes by the
// driver; see docs/panels.md). The bus here only counts bytes, so the figures are pure CPU.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "q3d/ports/driver.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/partial.hpp"

namespace {

using namespace q3d::ports;

struct null_bus {
    std::uint64_t bytes = 0;
    q3d::status command(std::uint8_t, const std::uint8_t*, std::size_t n) { bytes += 1 + n; return q3d::status::ok; }
    q3d::status pixels(const std::uint8_t* p, std::size_t n) {
        benchmark::DoNotOptimize(p);
        bytes += n;
        return q3d::status::ok;
    }
    q3d::status set_reset(bool) { return q3d::status::ok; }
    q3d::status set_backlight(std::uint8_t) { return q3d::status::ok; }
    void delay_ms(std::uint32_t) {}
};

constexpr int W = 240, H = 240, lines = 16;

template <class F>
std::vector<F> test_frame() {
    std::vector<F> f(std::size_t(W) * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) f[std::size_t(y) * W + std::size_t(x)] = F::from_rgb8(unsigned(x), unsigned(y), unsigned(x ^ y));
    return f;
}

// One 240x240 frame sent as 16-line bands, each band a view into `frame` (no copy).
template <class F, class Send>
void send_frame(std::vector<F>& frame, Send&& send) {
    for (int y0 = 0; y0 < H; y0 += lines) {
        q3d::framebuffer<F> band(frame.data() + std::size_t(y0) * W, W, lines, W, y0);
        benchmark::DoNotOptimize(send(band));
    }
}

template <class F>
void BM_FullFrame(benchmark::State& state) {
    null_bus bus;
    panel_driver<null_bus> drv(bus, st7789::panel_240x240);
    auto frame = test_frame<F>();
    for (auto _ : state) send_frame(frame, [&](const q3d::framebuffer<F>& b) { return drv.write_band(b); });
    state.SetBytesProcessed(std::int64_t(state.iterations()) * W * H * 2);
}
BENCHMARK_TEMPLATE(BM_FullFrame, q3d::rgb565_be)->Name("full_frame/rgb565_be_as_is");
BENCHMARK_TEMPLATE(BM_FullFrame, q3d::rgb888)->Name("full_frame/rgb888_converted");

void BM_FrameDiff(benchmark::State& state) {
    null_bus bus;
    panel_driver<null_bus> drv(bus, st7789::panel_240x240);
    auto frame = test_frame<q3d::rgb565_be>();
    std::vector<q3d::rgb565_be> prev(frame.size());
    frame_diff<q3d::rgb565_be> diff(prev.data(), W, H);
    send_frame(frame, [&](const auto& b) { return diff.send_band(drv, b); });
    int n = 0;
    for (auto _ : state) {
        if (state.range(0) != 0) frame[std::size_t(100) * W + 100].v = static_cast<std::uint16_t>(++n);  // one pixel
        send_frame(frame, [&](const auto& b) { return diff.send_band(drv, b); });
    }
}
BENCHMARK(BM_FrameDiff)->Arg(0)->Arg(1)->ArgNames({"changed_pixel"})->Name("frame_diff");

void BM_RowHash(benchmark::State& state) {
    null_bus bus;
    panel_driver<null_bus> drv(bus, st7789::panel_240x240);
    auto frame = test_frame<q3d::rgb565_be>();
    const int g = int(state.range(0));
    std::vector<std::uint32_t> hashes(std::size_t(row_hash_diff<q3d::rgb565_be>::groups_for(H, g)));
    row_hash_diff<q3d::rgb565_be> diff(hashes.data(), W, H, g);
    send_frame(frame, [&](const auto& b) { return diff.send_band(drv, b); });
    for (auto _ : state) send_frame(frame, [&](const auto& b) { return diff.send_band(drv, b); });
}
BENCHMARK(BM_RowHash)->Arg(1)->Arg(16)->ArgNames({"rows_per_hash"})->Name("row_hash_diff/unchanged");

} // namespace

BENCHMARK_MAIN();
