// q3d/ports/controllers/ili9341.hpp - Ilitek ILI9341: 240x320 glass filling its 240x320 memory, BGR
// order, no inversion, so no offsets in any rotation.
// Rotations: 0 = MX, 1 = MV, 2 = MY, 3 = MX|MY|MV (each with BGR; a quarter turn clockwise each).
// The vendor table: power control, VCOM, frame rate, display function and gamma values from the
// datasheet's recommended sequence as used by the well-known drivers.
#pragma once
#include <cstdint>

#include "q3d/ports/panel_config.hpp"

namespace q3d::ports::ili9341 {

inline constexpr std::uint8_t init_table[] = {
    0xCF, 3, 0x00, 0xC1, 0x30,              // power control B
    0xED, 4, 0x64, 0x03, 0x12, 0x81,        // power on sequence control
    0xE8, 3, 0x85, 0x00, 0x78,              // driver timing control A
    0xCB, 5, 0x39, 0x2C, 0x00, 0x34, 0x02,  // power control A
    0xF7, 1, 0x20,                          // pump ratio control
    0xEA, 2, 0x00, 0x00,                    // driver timing control B
    0xC0, 1, 0x23,                          // PWCTR1: GVDD 4.6 V
    0xC1, 1, 0x10,                          // PWCTR2
    0xC5, 2, 0x3E, 0x28,                    // VMCTR1: VCOMH, VCOML
    0xC7, 1, 0x86,                          // VMCTR2
    0xB1, 2, 0x00, 0x18,                    // FRMCTR1: 79 Hz
    0xB6, 3, 0x08, 0x82, 0x27,              // DFUNCTR
    0xF2, 1, 0x00,                          // 3-gamma off
    0x26, 1, 0x01,                          // GAMSET: curve 1
    0xE0, 15, 0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09, 0x00,  // PGAMCTRL
    0xE1, 15, 0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36, 0x0F,  // NGAMCTRL
};

[[nodiscard]] constexpr panel_config make() {
    panel_config c;
    c.controller = "ili9341";
    c.variant = "240x320";
    c.width = 240;
    c.height = 320;
    c.mem_cols = 240;
    c.mem_rows = 320;
    set_madctl(c, {true, false, true});  // memory columns mirrored for rotation 0, BGR glass
    c.invert = false;
    c.colmod = dcs::colmod_16bpp;
    c.init = init_table;
    c.init_len = sizeof(init_table);
    return c;
}

inline constexpr panel_config panel_240x320 = make();
static_assert(panel_config_valid(panel_240x320));

} // namespace q3d::ports::ili9341
