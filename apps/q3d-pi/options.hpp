// apps/q3d-pi/options.hpp - q3d-pi's command line (its options: docs/raspberry-pi.md).
#pragma once
#include <cstdint>
#include <string>

namespace q3d::pi {

struct options {
    std::string panel = "st7789";
    int width = 0, height = 0;  // --size; 0: the controller's first variant
    int rotation = 0;
    bool mirror = false, bgr = false, invert = false;
    std::string spi = "/dev/spidev0.0";
    std::uint32_t hz = 62'500'000;
    int spi_mode = 0;
    int dc = 25, rst = 27, bl = 18;
    std::string chip;  // empty: by label (pinctrl-rp1, pinctrl-bcm2711, pinctrl-bcm2835)
    std::string board;
    std::string scene = "teapot", mesh;
    std::string shading = "adaptive";
    int k = 3;
    double budget = 1.0;
    int band = 16;
    bool partial = false;
    std::string diff = "prev";
    int frames = 0;  // 0: until interrupted
    bool pattern = false, no_overlay = false, stats = false, dry_run = false;
    std::string output;  // -o: the glass of the last frame (with --dry-run)
};

// Parses argv[1..]. Returns -1 to go on, else the exit code (0 after --help / --board list, 2 after a
// usage error, printed as "q3d-pi: what (see q3d-pi --help)").
int parse_options(int argc, char** argv, options& o);

// "q3d-pi: what" on stderr; returns 1.
int fail(const std::string& what);

} // namespace q3d::pi
