// q3d/ports/controllers/st7735.hpp - Sitronix ST7735R: 132x162 memory; the glass variants ("tabs", named
// after the colour of the protective film's tab) sit at different places in it, hence the offsets.
//   128x160 green tab: memory cols 2..129, rows 1..160: 2/1, 1/2, 2/1, 1/2 (x/y by rotation);
//   128x128 green tab (1.44"): cols 2..129, rows 31..158: 2/3, 3/2, 2/31, 31/2;
//   80x160 mini (sold as "160x80", 0.96"): cols 28..107, rows 2..161: 24/0, 0/28, 28/2, 2/24.
// All three are BGR glass without inversion. COLMOD 0x05 is the ST7735's spelling of 16 bpp.
// Rotations: 0 = MX|MY, 1 = MY|MV, 2 = none, 3 = MX|MV (the module's natural orientation is the memory
// turned half a turn), each a quarter turn clockwise.
// The vendor table: frame rate, inversion control, power and gamma values of the datasheet example as
// used by the well-known "R" initialisation.
#pragma once
#include <cstdint>

#include "q3d/ports/panel_config.hpp"

namespace q3d::ports::st7735 {

inline constexpr std::uint8_t init_table[] = {
    0xB1, 3, 0x01, 0x2C, 0x2D,                    // FRMCTR1: normal mode frame rate
    0xB2, 3, 0x01, 0x2C, 0x2D,                    // FRMCTR2: idle mode
    0xB3, 6, 0x01, 0x2C, 0x2D, 0x01, 0x2C, 0x2D,  // FRMCTR3: partial mode
    0xB4, 1, 0x07,                                // INVCTR: no line inversion
    0xC0, 3, 0xA2, 0x02, 0x84,                    // PWCTR1: -4.6 V, auto mode
    0xC1, 1, 0xC5,                                // PWCTR2: VGH25 2.4 V, VGSEL -10, VGH = 3 * AVDD
    0xC2, 2, 0x0A, 0x00,                          // PWCTR3
    0xC3, 2, 0x8A, 0x2A,                          // PWCTR4
    0xC4, 2, 0x8A, 0xEE,                          // PWCTR5
    0xC5, 1, 0x0E,                                // VMCTR1
    0xE0, 16, 0x02, 0x1C, 0x07, 0x12, 0x37, 0x32, 0x29, 0x2D, 0x29, 0x25, 0x2B, 0x39, 0x00, 0x01, 0x03, 0x10,  // GMCTRP1
    0xE1, 16, 0x03, 0x1D, 0x07, 0x06, 0x2E, 0x2C, 0x29, 0x2D, 0x2E, 0x2E, 0x37, 0x3F, 0x00, 0x00, 0x02, 0x10,  // GMCTRN1
};

[[nodiscard]] constexpr panel_config make(const char* variant, std::uint16_t w, std::uint16_t h, xy_offset o0,
                                          xy_offset o1, xy_offset o2, xy_offset o3) {
    panel_config c;
    c.controller = "st7735";
    c.variant = variant;
    c.width = w;
    c.height = h;
    c.mem_cols = 132;
    c.mem_rows = 162;
    set_madctl(c, {true, true, true});  // the memory turned half a turn for rotation 0, BGR glass
    c.offsets[0] = o0;
    c.offsets[1] = o1;
    c.offsets[2] = o2;
    c.offsets[3] = o3;
    c.invert = false;
    c.colmod = 0x05;
    c.init = init_table;
    c.init_len = sizeof(init_table);
    c.dispon_wait_ms = 100;
    return c;
}

inline constexpr panel_config panel_128x160 = make("128x160", 128, 160, {2, 1}, {1, 2}, {2, 1}, {1, 2});
inline constexpr panel_config panel_128x128 = make("128x128", 128, 128, {2, 3}, {3, 2}, {2, 31}, {31, 2});
inline constexpr panel_config panel_80x160 = make("80x160", 80, 160, {24, 0}, {0, 28}, {28, 2}, {2, 24});

static_assert(panel_config_valid(panel_128x160) && panel_config_valid(panel_128x128) &&
              panel_config_valid(panel_80x160));

} // namespace q3d::ports::st7735
