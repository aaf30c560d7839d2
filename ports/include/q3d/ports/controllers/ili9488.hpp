// q3d/ports/controllers/ili9488.hpp - Ilitek ILI9488: 320x480 glass filling its memory, BGR order.
// Over SPI it only does 18 bits per pixel (COLMOD 0x66, three bytes per pixel, 6 significant bits each):
// feed it rgb666 bands, or the driver converts other formats chunk by chunk.
// Rotations: 0 = MX, 1 = MV, 2 = MY, 3 = MX|MY|MV (with BGR), each a quarter turn clockwise.
// The vendor table: gamma, power, VCOM, interface, frame rate and inversion-control values from the
// datasheet's recommended sequence as used by the well-known drivers.
#pragma once
#include <cstdint>

#include "q3d/ports/panel_config.hpp"

namespace q3d::ports::ili9488 {

inline constexpr std::uint8_t init_table[] = {
    0xE0, 15, 0x00, 0x03, 0x09, 0x08, 0x16, 0x0A, 0x3F, 0x78, 0x4C, 0x09, 0x0A, 0x08, 0x16, 0x1A, 0x0F,  // PGAMCTRL
    0xE1, 15, 0x00, 0x16, 0x19, 0x03, 0x0F, 0x05, 0x32, 0x45, 0x46, 0x04, 0x0E, 0x0D, 0x35, 0x37, 0x0F,  // NGAMCTRL
    0xC0, 2, 0x17, 0x15,        // power control 1
    0xC1, 1, 0x41,              // power control 2
    0xC5, 3, 0x00, 0x12, 0x80,  // VCOM control
    0xB0, 1, 0x00,              // interface mode control
    0xB1, 1, 0xA0,              // frame rate 60 Hz
    0xB4, 1, 0x02,              // display inversion control: 2-dot
    0xB6, 3, 0x02, 0x02, 0x3B,  // display function control
    0xE9, 1, 0x00,              // set image function: 24-bit data bus off
    0xF7, 4, 0xA9, 0x51, 0x2C, 0x82,  // adjust control 3
};

[[nodiscard]] constexpr panel_config make() {
    panel_config c;
    c.controller = "ili9488";
    c.variant = "320x480";
    c.width = 320;
    c.height = 480;
    c.mem_cols = 320;
    c.mem_rows = 480;
    set_madctl(c, {true, false, true});  // memory columns mirrored for rotation 0, BGR glass
    c.invert = false;
    c.colmod = dcs::colmod_18bpp;
    c.init = init_table;
    c.init_len = sizeof(init_table);
    return c;
}

inline constexpr panel_config panel_320x480 = make();
static_assert(panel_config_valid(panel_320x480));

} // namespace q3d::ports::ili9488
