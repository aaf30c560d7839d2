// threaded_bus (the asynchronous contract over a sending thread, what q3d-pi uses): double-buffered
// bands over it put exactly the bytes of the blocking path on the wire, and failures come back.
#include <gtest/gtest.h>

#include <vector>

#include "panel_log.hpp"
#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/linux/threaded_bus.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/test_pattern.hpp"

namespace {

using namespace q3d::ports;
using q3d::rgb565_be;
using q3d::status;
using q3d::test::recorder;

auto pattern(int w, int h) {
    return [=](q3d::framebuffer<rgb565_be>& b, q3d::depth_buffer*) {
        draw_test_pattern(b, w, h, "t");
        return status::ok;
    };
}

TEST(ThreadedBus, DoubleBufferedBandsSendTheBlockingPathsBytes) {
    recorder sync_rec, thr_rec;
    {
        panel_driver<recording_bus> drv(sync_rec.bus, st7789::panel_240x240);
        ASSERT_EQ(drv.init(), status::ok);
        std::vector<rgb565_be> band(240u * 16);
        band_sink<recording_bus> sink(drv);
        ASSERT_EQ(q3d::render_bands<rgb565_be>(240, 240, 16, band.data(), nullptr, pattern(240, 240),
                                               sink.callback<rgb565_be>()),
                  status::ok);
    }
    bus_adapter<recording_bus> inner(thr_rec.bus);
    linux_io::threaded_bus bus(inner);
    panel_driver<linux_io::threaded_bus> drv(bus, st7789::panel_240x240);
    ASSERT_EQ(drv.init(), status::ok);
    std::vector<rgb565_be> a(240u * 16), b(a.size());
    band_sink<linux_io::threaded_bus> sink(drv);
    ASSERT_EQ(render_bands_double(240, 240, 16, a.data(), b.data(), nullptr, pattern(240, 240), sink), status::ok);
    EXPECT_EQ(bus.transfers_started(), 15u);
    EXPECT_EQ(thr_rec.text(), sync_rec.text());
}

TEST(ThreadedBus, ATransferFailureIsReturnedByWaitAndBlocksLaterCalls) {
    recorder rec;
    bus_adapter<recording_bus> inner(rec.bus);
    linux_io::threaded_bus bus(inner);
    const std::uint8_t px[4] = {1, 2, 3, 4};
    rec.bus.fail_after(0);
    ASSERT_EQ(bus.start_pixels(px, 4), status::ok);
    EXPECT_EQ(bus.command(0x29, nullptr, 0), status::bus_error) << "the failure surfaces before the next call";
    EXPECT_EQ(bus.wait(), status::bus_error);
    EXPECT_EQ(bus.wait(), status::ok) << "collected once";
    EXPECT_EQ(bus.start_pixels(nullptr, 4), status::bad_argument);
}

} // namespace
