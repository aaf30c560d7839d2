// examples/firmware/main.cpp - a firmware to start from: a lit teapot (a meshc mesh in flash) on an
// ST7789 240x240 panel, drawn in bands and double-buffered: band n+1 is drawn while the DMA sends
// band n (q3d/ports/band_sink.hpp: render_bands_double over the asynchronous bus, spi_dma_bus.hpp).
// It prints the CRC-32 of the frame's pixel bytes; the host build prints the same CRC (CI compares).
//
// RAM (EXAMPLE_BAND_LINES rows per band, 240 pixels wide, RGB565): two colour bands and one depth
// band, 3 * 480 * lines bytes (6 lines, the micro:bit build: 8,640 bytes), the scene with its 1 KiB
// t^n table, and the stack that the linker script reserves (Q3D_STACK_BYTES_PHONG). Everything else
// is flash.
// With EXAMPLE_FAST_PATH (not on the micro:bit: 16 KiB of RAM) the scene also gets the memory of its
// fast path (q3d/scene.hpp): the teapot's vertex stage once a frame, and each band draws only its own
// triangles; scene_vertex_bytes and scene_bin_entries size it (83,240 bytes of vertices, 8,192 of
// bins in 16-line bands).
// The kernel is fixed at compile time, mode and features: one kernel linked.
#include <cstdint>

#include "board.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/controllers/st7789.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/scene.hpp"
#include "spi_dma_bus.hpp"
#include "teapot.hpp"
#if defined(Q3D_FW_BAREMETAL)
#include "baremetal.hpp"  // ports/mcu/baremetal: the stack high-water mark
#endif

#ifndef EXAMPLE_BAND_LINES
#define EXAMPLE_BAND_LINES 8
#endif
#ifndef EXAMPLE_FAST_PATH
#define EXAMPLE_FAST_PATH 1
#endif

namespace {

constexpr int width = 240, height = 240, band_lines = EXAMPLE_BAND_LINES;
using pixel = q3d::rgb565_be;  // RGB565 in the panel's byte order: a band streams as it is in RAM
using scene_type = q3d::scene<1, 9>;  // one light, a 513-entry t^n table
constexpr q3d::shading mode = q3d::shading::phong;  // one mode compiled in: the code stays small
constexpr unsigned features = q3d::shade::feature_specular;  // what the lighting needs: one kernel

pixel band_a[width * band_lines], band_b[width * band_lines];
std::uint16_t depth_band[width * band_lines];
#if EXAMPLE_FAST_PATH
alignas(4) std::uint8_t vertex_ram[q3d::scene_vertex_bytes(teapot.vertex_count, mode, features)];
std::uint16_t bins[q3d::scene_bin_entries(teapot.triangle_count, height, band_lines)];
#endif

void print_hex(const char* label, std::uint32_t v) {
    char text[9];
    for (int i = 0; i < 8; ++i) text[i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xFu];
    text[8] = 0;
    board::console(label);
    board::console(text);
    board::console("\n");
}

q3d::status set_up(scene_type& sc) {
    sc.model = teapot;
    sc.yaw = q3d::degrees(-30);
    sc.pitch = q3d::degrees(15);
    sc.background = {16, 24, 40};
    sc.material.diffuse = {200, 130, 96};
#if EXAMPLE_FAST_PATH
    sc.memory = {vertex_ram, sizeof vertex_ram, bins, sizeof bins / sizeof bins[0]};
#endif
    return q3d::prepare(sc, width, height);
}

// One band: clear it, draw the scene into it (clipped to the band by the library).
q3d::status draw_band(const scene_type& sc, q3d::framebuffer<pixel>& band, q3d::depth_buffer* z) {
    q3d::clear(band, pixel::from_rgb8(sc.background.r, sc.background.g, sc.background.b));
    return q3d::draw<mode, features>(sc, band, z);
}

} // namespace

#if defined(EXAMPLE_HOST)
std::uint32_t host_frame_crc(const scene_type& sc);  // host_reference.cpp
#endif

int main() {
    board::init();
    // Function-local statics: built here, not by static constructors (the start-up runs none).
    static example::spi_dma_bus bus;
    static q3d::ports::panel_driver<example::spi_dma_bus> panel(bus, q3d::ports::st7789::panel_240x240);
    static scene_type sc;
    if (panel.init() != q3d::status::ok || set_up(sc) != q3d::status::ok) {
        board::console("firmware: set-up failed\n");
        return 1;
    }
    board::glass_crc_reset();
    q3d::ports::band_sink<example::spi_dma_bus> sink(panel);
    const q3d::status s = q3d::ports::render_bands_double<pixel>(
        width, height, band_lines, band_a, band_b, depth_band,
        [](q3d::framebuffer<pixel>& band, q3d::depth_buffer* z) { return draw_band(sc, band, z); }, sink);
    if (s != q3d::status::ok) {
        board::console("firmware: frame failed: ");
        board::console(q3d::to_string(s));
        board::console("\n");
        return 2;
    }
    print_hex("frame crc32 ", board::glass_crc());
#if defined(EXAMPLE_HOST)
    const std::uint32_t whole = host_frame_crc(sc);
    print_hex("host full-frame render crc32 ", whole);
    if (whole != board::glass_crc()) return 3;
#endif
#if defined(Q3D_FW_BAREMETAL)
    // The linker script reserves the stack (CMakeLists: the mode's Q3D_STACK_BYTES_<MODE>); say what
    // the frame used of it, and fail if it went beyond.
    q3d_fw_write_number("stack bytes used ", q3d_fw_stack_used());
    q3d_fw_write_number("stack bytes reserved ", q3d_fw_stack_reserved());
    if (q3d_fw_stack_used() > q3d_fw_stack_reserved()) return 4;
#endif
    return 0;
}
