// q3d/ports/controllers/st7789.hpp - Sitronix ST7789: 240x320 memory, IPS glass (needs INVON), RGB order.
//
// Powers up in 18-bit mode: the driver always sends COLMOD 0x55. Four glass variants sit in the same
// 240x320 memory, hence the per-rotation offsets (the classic traps):
//   240x240: glass at memory rows 0..239, so +80 appears only where MY flips rows (rotations 2 and 3);
//   135x240: glass at memory cols 52..186, rows 40..279: 52/40, 40/53, 53/40, 40/52 (x/y by rotation);
//   240x280: glass at memory rows 20..299: 0/20, 20/0, 0/20, 20/0;  240x320: no offsets.
// Rotations: 0 = none, 1 = MX|MV, 2 = MX|MY, 3 = MY|MV (each a quarter turn clockwise).
// The vendor table: porch, gate, VCOM, power and gamma values as in the datasheet's example and the
// widely used vendor init for these modules.
#pragma once
#include <cstdint>

#include "q3d/ports/panel_config.hpp"

namespace q3d::ports::st7789 {

inline constexpr std::uint8_t init_table[] = {
    0xB2, 5, 0x0C, 0x0C, 0x00, 0x33, 0x33,  // PORCTRL: porch setting
    0xB7, 1, 0x35,                          // GCTRL: VGH 13.26 V, VGL -10.43 V
    0xBB, 1, 0x19,                          // VCOMS: 0.725 V
    0xC0, 1, 0x2C,                          // LCMCTRL
    0xC2, 1, 0x01,                          // VDVVRHEN: VDV and VRH from commands
    0xC3, 1, 0x12,                          // VRHS: 4.45 V
    0xC4, 1, 0x20,                          // VDVS: 0 V
    0xC6, 1, 0x0F,                          // FRCTRL2: 60 Hz
    0xD0, 2, 0xA4, 0xA1,                    // PWCTRL1: AVDD 6.8 V, AVCL -4.8 V, VDS 2.3 V
    0xE0, 14, 0xD0, 0x04, 0x0D, 0x11, 0x13, 0x2B, 0x3F, 0x54, 0x4C, 0x18, 0x0D, 0x0B, 0x1F, 0x23,  // PVGAMCTRL
    0xE1, 14, 0xD0, 0x04, 0x0C, 0x11, 0x13, 0x2C, 0x3F, 0x44, 0x51, 0x2F, 0x1F, 0x1F, 0x20, 0x23,  // NVGAMCTRL
};

[[nodiscard]] constexpr panel_config make(const char* variant, std::uint16_t w, std::uint16_t h, xy_offset o0,
                                          xy_offset o1, xy_offset o2, xy_offset o3) {
    panel_config c;
    c.controller = "st7789";
    c.variant = variant;
    c.width = w;
    c.height = h;
    c.mem_cols = 240;
    c.mem_rows = 320;
    set_madctl(c, {false, false, false});  // upright as the memory, RGB glass
    c.offsets[0] = o0;
    c.offsets[1] = o1;
    c.offsets[2] = o2;
    c.offsets[3] = o3;
    c.invert = true;
    c.colmod = dcs::colmod_16bpp;
    c.init = init_table;
    c.init_len = sizeof(init_table);
    return c;
}

inline constexpr panel_config panel_240x240 = make("240x240", 240, 240, {0, 0}, {0, 0}, {0, 80}, {80, 0});
inline constexpr panel_config panel_135x240 = make("135x240", 135, 240, {52, 40}, {40, 53}, {53, 40}, {40, 52});
inline constexpr panel_config panel_240x280 = make("240x280", 240, 280, {0, 20}, {20, 0}, {0, 20}, {20, 0});
inline constexpr panel_config panel_240x320 = make("240x320", 240, 320, {0, 0}, {0, 0}, {0, 0}, {0, 0});

static_assert(panel_config_valid(panel_240x240) && panel_config_valid(panel_135x240) &&
              panel_config_valid(panel_240x280) && panel_config_valid(panel_240x320));

} // namespace q3d::ports::st7789
