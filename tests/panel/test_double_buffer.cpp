// Double-buffered bands over the asynchronous bus contract: a mock DMA bus records
// that band n+1 was drawn while band n was in flight, that no buffer changed while on the wire, and that
// the bytes on the wire are exactly those of the synchronous path (whole bands and partial updates).
#include <gtest/gtest.h>

#include <vector>

#include "panel_log.hpp"
#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/mock/dma_bus.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/partial.hpp"
#include "q3d/ports/test_pattern.hpp"

namespace {

using namespace q3d::ports;
using q3d::framebuffer;
using q3d::rgb565_be;
using q3d::status;
using q3d::test::recorder;

static_assert(is_async_bus_v<mock_dma_bus>);
static_assert(!is_async_bus_v<recording_bus>);
static_assert(!is_async_bus_v<int>);

constexpr int lines = 16;

// Draws the test pattern with a per-frame note (so frames differ), and tells the DMA model.
template <class Note>
auto pattern_draw(int w, int h, Note note, mock_dma_bus* dma) {
    return [=](framebuffer<rgb565_be>& b, q3d::depth_buffer*) {
        if (dma != nullptr) dma->note_work();
        draw_test_pattern(b, w, h, note);
        return status::ok;
    };
}

// The synchronous reference: render_bands into one buffer over the recording bus.
std::string sync_frames(const panel_config& cfg, int frames) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, cfg);
    EXPECT_EQ(drv.init(), status::ok);
    std::vector<rgb565_be> band(std::size_t(drv.width()) * lines);
    band_sink<recording_bus> sink(drv);
    for (int f = 0; f < frames; ++f) {
        const char* note = f == 0 ? "one" : "two";
        EXPECT_EQ(q3d::render_bands<rgb565_be>(drv.width(), drv.height(), lines, band.data(), nullptr,
                                               pattern_draw(drv.width(), drv.height(), note, nullptr),
                                               sink.callback<rgb565_be>()),
                  status::ok);
    }
    return rec.text();
}

TEST(DoubleBuffer, DrawingOverlapsTheTransferAndTheWireIsUnchanged) {
    const panel_config& cfg = st7789::panel_240x240;
    recorder rec;
    mock_dma_bus dma(rec.bus);
    panel_driver<mock_dma_bus> drv(dma, cfg);
    ASSERT_EQ(drv.init(), status::ok);
    std::vector<rgb565_be> a(std::size_t(drv.width()) * lines), b(a.size());
    band_sink<mock_dma_bus> sink(drv);
    for (int f = 0; f < 2; ++f) {
        const char* note = f == 0 ? "one" : "two";
        ASSERT_EQ(render_bands_double(drv.width(), drv.height(), lines, a.data(), b.data(), nullptr,
                                      pattern_draw(drv.width(), drv.height(), note, &dma), sink),
                  status::ok);
        EXPECT_FALSE(dma.busy()) << "the last band is waited for";
    }
    const std::size_t bands = 2 * ((240 + lines - 1) / lines);
    EXPECT_EQ(dma.transfers_started(), bands);
    EXPECT_EQ(dma.work_noted(), bands);
    EXPECT_EQ(dma.work_overlapped(), bands - 2) << "every band but each frame's first drawn during a transfer";
    EXPECT_FALSE(dma.corrupted());
    EXPECT_FALSE(drv.async()) << "the driver is back to blocking writes";
    EXPECT_EQ(rec.text(), sync_frames(cfg, 2));
}

TEST(DoubleBuffer, BlockingBusSendsTheSameBytes) {
    const panel_config& cfg = ili9341::panel_240x320;
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, cfg);
    ASSERT_EQ(drv.init(), status::ok);
    EXPECT_FALSE(drv.set_async(true)) << "a blocking bus stays blocking";
    std::vector<rgb565_be> a(std::size_t(drv.width()) * lines), b(a.size());
    band_sink<recording_bus> sink(drv);
    for (int f = 0; f < 2; ++f) {
        const char* note = f == 0 ? "one" : "two";
        ASSERT_EQ(render_bands_double(drv.width(), drv.height(), lines, a.data(), b.data(), nullptr,
                                      pattern_draw(drv.width(), drv.height(), note, nullptr), sink),
                  status::ok);
    }
    EXPECT_EQ(rec.text(), sync_frames(cfg, 2));
}

TEST(DoubleBuffer, PartialUpdatesOverTheDmaBusMatchTheBlockingOnes) {
    const panel_config& cfg = st7789::panel_240x240;
    auto run = [&](auto& bus, bool dbl, mock_dma_bus* dma) {
        using Bus = std::decay_t<decltype(bus)>;
        panel_driver<Bus> drv(bus, cfg);
        EXPECT_EQ(drv.init(), status::ok);
        std::vector<std::uint32_t> hashes(240);
        row_hash_diff<rgb565_be> diff(hashes.data(), 240, 240, 1);
        band_sink<Bus, row_hash_diff<rgb565_be>> sink(drv, diff);
        std::vector<rgb565_be> a(240u * lines), b(a.size());
        for (int f = 0; f < 3; ++f) {
            const char* note = f == 0 ? "one" : "two";  // frames 2 and 3 equal: nothing sent for 3
            auto draw = pattern_draw(240, 240, note, dma);
            const status s = dbl ? render_bands_double(240, 240, lines, a.data(), b.data(), nullptr, draw, sink)
                                 : q3d::render_bands<rgb565_be>(240, 240, lines, a.data(), nullptr, draw,
                                                                sink.template callback<rgb565_be>());
            EXPECT_EQ(s, status::ok);
        }
    };
    recorder sync_rec, dma_rec;
    run(sync_rec.bus, false, nullptr);
    mock_dma_bus dma(dma_rec.bus);
    run(dma, true, &dma);
    EXPECT_FALSE(dma.corrupted());
    EXPECT_GT(dma.work_overlapped(), 0u);
    EXPECT_EQ(dma_rec.text(), sync_rec.text());
}

TEST(DoubleBuffer, TheMockCatchesABufferChangedInFlight) {
    // One buffer passed twice: band n+1 is drawn into the bytes band n is still sending.
    recorder rec;
    mock_dma_bus dma(rec.bus);
    panel_driver<mock_dma_bus> drv(dma, st7789::panel_240x240);
    ASSERT_EQ(drv.init(), status::ok);
    std::vector<rgb565_be> a(240u * lines);
    band_sink<mock_dma_bus> sink(drv);
    ASSERT_EQ(render_bands_double(240, 240, lines, a.data(), a.data(), nullptr,
                                  pattern_draw(240, 240, "x", &dma), sink),
              status::ok);
    EXPECT_TRUE(dma.corrupted());
}

TEST(DoubleBuffer, ATransferFailureStopsTheFrameAfterTheTransferInFlight) {
    recorder rec;
    mock_dma_bus dma(rec.bus);
    panel_driver<mock_dma_bus> drv(dma, st7789::panel_240x240);
    ASSERT_EQ(drv.init(), status::ok);
    std::vector<rgb565_be> a(240u * lines), b(a.size());
    band_sink<mock_dma_bus> sink(drv);
    rec.bus.fail_after(4);  // window (3 commands) and the first band, then the wire fails
    int drawn = 0;
    auto draw = [&](framebuffer<rgb565_be>& band, q3d::depth_buffer*) {
        ++drawn;
        draw_test_pattern(band, 240, 240);
        return status::ok;
    };
    EXPECT_EQ(render_bands_double(240, 240, lines, a.data(), b.data(), nullptr, draw, sink), status::bus_error);
    EXPECT_EQ(drawn, 3) << "band 1 sent, band 2 fails while band 3 is drawn, then the frame stops";
    EXPECT_FALSE(dma.busy());
    EXPECT_FALSE(drv.async());
}

TEST(DoubleBuffer, BadArguments) {
    recorder rec;
    mock_dma_bus dma(rec.bus);
    panel_driver<mock_dma_bus> drv(dma, st7789::panel_240x240);
    band_sink<mock_dma_bus> sink(drv);
    std::vector<rgb565_be> a(240u * lines);
    auto draw = pattern_draw(240, 240, "x", nullptr);
    EXPECT_EQ(render_bands_double(240, 240, lines, a.data(), static_cast<rgb565_be*>(nullptr), nullptr, draw, sink),
              status::bad_argument);
    EXPECT_EQ(render_bands_double(0, 240, lines, a.data(), a.data(), nullptr, draw, sink), status::bad_argument);
    EXPECT_EQ(render_bands_double(240, 240, 0, a.data(), a.data(), nullptr, draw, sink), status::bad_argument);
    EXPECT_EQ(dma.start_pixels(nullptr, 3), status::bad_argument);
}

} // namespace
