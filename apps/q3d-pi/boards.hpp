// apps/q3d-pi/boards.hpp - pin and panel presets for Raspberry Pi panel modules and HATs whose
// vendors publish the pinout (docs/raspberry-pi.md has the wiring tables and the sources).
#pragma once
#include <cstddef>

namespace q3d::pi {

struct board {
    const char* name;
    const char* what;      // the module as sold
    const char* panel;     // controller
    int width, height;     // glass size (either orientation)
    int rotation;
    const char* spi;       // CE0 = spidev0.0, CE1 = spidev0.1
    int dc, rst, bl;       // BCM numbers; -1: not wired
    int spi_mode;          // 3 for modules without CS
};

extern const board boards[];
extern const std::size_t board_count;

// Case-sensitive lookup; null when unknown.
const board* find_board(const char* name);

} // namespace q3d::pi
