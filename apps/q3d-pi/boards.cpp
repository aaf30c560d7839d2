// apps/q3d-pi/boards.cpp - the presets (pins from each vendor's published pinout).
#include "boards.hpp"

#include <cstring>

namespace q3d::pi {

const board boards[] = {
    // Our default wiring for loose modules (docs/raspberry-pi.md): DC 25, RST 27, BL 18 on CE0.
    {"st7789-module", "ST7789 240x240 module with CS, wired as docs/raspberry-pi.md", "st7789", 240, 240, 0,
     "/dev/spidev0.0", 25, 27, 18, 0},
    {"st7789-nocs", "ST7789 240x240 7-pin module without CS (SPI mode 3)", "st7789", 240, 240, 0,
     "/dev/spidev0.0", 25, 27, 18, 3},
    {"ili9341-module", "ILI9341 240x320 module, wired as docs/raspberry-pi.md", "ili9341", 240, 320, 0,
     "/dev/spidev0.0", 25, 27, 18, 0},
    // Waveshare 1.28inch round LCD module (GC9A01): DIN MOSI, CLK SCLK, CS CE0, DC 25, RST 27, BL 18.
    {"waveshare-1.28-round", "Waveshare 1.28inch round LCD module (GC9A01 240x240)", "gc9a01", 240, 240, 0,
     "/dev/spidev0.0", 25, 27, 18, 0},
    // Waveshare 1.44inch LCD HAT (ST7735S 128x128): CS CE0, DC 25, RST 27, BL 24.
    {"waveshare-1.44-hat", "Waveshare 1.44inch LCD HAT (ST7735S 128x128)", "st7735", 128, 128, 0,
     "/dev/spidev0.0", 25, 27, 24, 0},
    // Pimoroni Display HAT Mini (ST7789 320x240): CS CE1, DC 9, backlight 13, no reset line.
    {"pimoroni-displayhatmini", "Pimoroni Display HAT Mini (ST7789 320x240, landscape)", "st7789", 240, 320, 1,
     "/dev/spidev0.1", 9, -1, 13, 0},
};
const std::size_t board_count = sizeof(boards) / sizeof(boards[0]);

const board* find_board(const char* name) {
    for (const board& b : boards)
        if (std::strcmp(b.name, name) == 0) return &b;
    return nullptr;
}

} // namespace q3d::pi
