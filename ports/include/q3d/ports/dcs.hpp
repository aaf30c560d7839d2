// q3d/ports/dcs.hpp - MIPI DCS command bytes and MADCTL bits shared by the DCS-style SPI controllers
// (ST7789, ST7735, ILI9341, ILI9488, GC9A01). Values are from the MIPI DCS specification and the
// controllers' datasheets.
#pragma once
#include <cstdint>

namespace q3d::ports::dcs {

inline constexpr std::uint8_t swreset = 0x01;  // software reset: wait 5 ms (after a hardware reset) or 120 ms
inline constexpr std::uint8_t slpin = 0x10;    // sleep in
inline constexpr std::uint8_t slpout = 0x11;   // sleep out: wait 120 ms before the next sleep change
inline constexpr std::uint8_t noron = 0x13;    // normal display mode on
inline constexpr std::uint8_t invoff = 0x20;   // display inversion off
inline constexpr std::uint8_t invon = 0x21;    // display inversion on (IPS ST7789 panels need it)
inline constexpr std::uint8_t dispoff = 0x28;  // display off (memory kept, glass blank)
inline constexpr std::uint8_t dispon = 0x29;   // display on
inline constexpr std::uint8_t caset = 0x2A;    // column address set: xs hi, xs lo, xe hi, xe lo (xe inclusive)
inline constexpr std::uint8_t raset = 0x2B;    // row address set: ys hi, ys lo, ye hi, ye lo (ye inclusive)
inline constexpr std::uint8_t ramwr = 0x2C;    // memory write: fills the window row by row, wrapping
inline constexpr std::uint8_t teoff = 0x34;    // tearing effect line off
inline constexpr std::uint8_t teon = 0x35;     // tearing effect line on: 1 parameter (0 = V-blank only)
inline constexpr std::uint8_t madctl = 0x36;   // memory data access control: 1 parameter (bits below)
inline constexpr std::uint8_t colmod = 0x3A;   // interface pixel format: 1 parameter

// MADCTL bits.
inline constexpr std::uint8_t madctl_my = 0x80;   // row address order (mirror memory rows)
inline constexpr std::uint8_t madctl_mx = 0x40;   // column address order (mirror memory columns)
inline constexpr std::uint8_t madctl_mv = 0x20;   // row / column exchange
inline constexpr std::uint8_t madctl_ml = 0x10;   // vertical refresh order (scan direction only)
inline constexpr std::uint8_t madctl_bgr = 0x08;  // send B where the glass expects R
inline constexpr std::uint8_t madctl_mh = 0x04;   // horizontal refresh order (scan direction only)

// COLMOD values. The low three bits select the interface format on every controller here, so ST7735's
// 0x05 and ST7789's 0x55 are both 16 bits per pixel.
inline constexpr std::uint8_t colmod_16bpp = 0x55;
inline constexpr std::uint8_t colmod_18bpp = 0x66;

// Bytes per pixel on the wire for a COLMOD value: 2 (16 bpp), 3 (18 bpp) or 0 (not supported by q3d).
[[nodiscard]] constexpr int colmod_bytes_per_pixel(std::uint8_t v) {
    switch (v & 0x07u) {
    case 0x05: return 2;
    case 0x06: return 3;
    default: return 0;
    }
}

} // namespace q3d::ports::dcs
