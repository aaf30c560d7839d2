// apps/q3d-pi/options.cpp - see options.hpp. A table of options, each with its parser.
#include "options.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <vector>

#include "boards.hpp"
#include "scenes/scenes.hpp"

namespace q3d::pi {
namespace {

struct opt {
    const char* name;
    const char* metavar;  // null: a flag
    const char* help;
    std::function<bool(const char*)> set;  // false: bad value
};

bool to_int(const char* s, long lo, long hi, int& out) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s, &end, 0);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) return false;
    out = static_cast<int>(v);
    return true;
}

bool to_size(const char* s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s, "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') || a < 1 || b < 1 ||
        a > 4096 || b > 4096)
        return false;
    w = a;
    h = b;
    return true;
}

bool one_of(const char* s, std::initializer_list<const char*> words, std::string& out) {
    for (const char* w : words)
        if (std::strcmp(s, w) == 0) {
            out = s;
            return true;
        }
    return false;
}

int usage(const std::string& what) {
    std::fprintf(stderr, "q3d-pi: %s (see q3d-pi --help)\n", what.c_str());
    return 2;
}

void print_boards() {
    std::printf("board                    panel    size     rot  spi             DC  RST  BL  mode  module\n");
    for (std::size_t i = 0; i < board_count; ++i) {
        const board& b = boards[i];
        std::printf("%-24s %-8s %3dx%-4d %d    %-15s %-3d %-4d %-3d %d     %s\n", b.name, b.panel, b.width, b.height,
                    b.rotation, b.spi, b.dc, b.rst, b.bl, b.spi_mode, b.what);
    }
}

std::vector<opt> table(options& o, bool& help) {
    auto flag = [](bool& b) { return [&b](const char*) { return b = true; }; };
    auto integer = [](int& v, long lo, long hi) { return [&v, lo, hi](const char* s) { return to_int(s, lo, hi, v); }; };
    auto text = [](std::string& v) { return [&v](const char* s) { return (v = s), true; }; };
    return {
        {"--panel", "NAME", "controller: st7789, ili9341, st7735, gc9a01, ili9488",
         [&o](const char* s) { return one_of(s, {"st7789", "ili9341", "st7735", "gc9a01", "ili9488"}, o.panel); }},
        {"--size", "WxH", "glass size in either orientation (default: the controller's first variant)",
         [&o](const char* s) { return to_size(s, o.width, o.height); }},
        {"--rotation", "R", "quarter turns clockwise, 0..3", integer(o.rotation, 0, 3)},
        {"--mirror", nullptr, "mirror the image horizontally", flag(o.mirror)},
        {"--bgr", nullptr, "swap the colour order from the panel's default (red and blue swapped)", flag(o.bgr)},
        {"--invert", nullptr, "swap the inversion from the panel's default (colours inverted)", flag(o.invert)},
        {"--spi", "DEV", "spidev device (default /dev/spidev0.0 = CE0; /dev/spidev0.1 = CE1)", text(o.spi)},
        {"--hz", "HZ", "SPI pixel clock (default 62500000; commands go at <= 10 MHz)",
         [&o](const char* s) {
             int v = 0;
             if (!to_int(s, 1, 200'000'000, v)) return false;
             o.hz = static_cast<std::uint32_t>(v);
             return true;
         }},
        {"--spi-mode", "M", "SPI mode 0..3 (3 for modules without CS)", integer(o.spi_mode, 0, 3)},
        {"--dc", "N", "DC line, BCM number (default 25; required: -1 is refused with the reason)", integer(o.dc, -1, 511)},
        {"--rst", "N", "RESET line, BCM number (default 27; -1: not wired)", integer(o.rst, -1, 511)},
        {"--bl", "N", "backlight line, BCM number (default 18; -1: not wired)", integer(o.bl, -1, 511)},
        {"--chip", "NAME|LABEL|PATH", "gpiochip (default: found by label pinctrl-rp1/-bcm2711/-bcm2835)", text(o.chip)},
        {"--board", "NAME", "pins and panel of a known module or HAT ('--board list' prints them)", text(o.board)},
        {"--scene", "NAME", "built-in scene (default teapot)", text(o.scene)},
        {"--mesh", "FILE", "a mesh file (glTF, FBX, COLLADA, PLY, OFF, OBJ, STL, ...) instead of a scene", text(o.mesh)},
        {"--shading", "MODE", "flat, gouraud, phong, combined, adaptive (default)",
         [&o](const char* s) { return one_of(s, {"flat", "gouraud", "phong", "combined", "adaptive"}, o.shading); }},
        {"--k", "N", "combined shading: exact values every 2^N pixels (default 3)", integer(o.k, 0, 8)},
        {"--budget", "LSB", "adaptive shading: error budget in LSB of an 8-bit channel (default 1)",
         [&o](const char* s) {
             char* end = nullptr;
             const double v = std::strtod(s, &end);
             if (end == s || *end != '\0' || !(v >= 0.0 && v <= 255.0)) return false;
             o.budget = v;
             return true;
         }},
        {"--band", "LINES", "rows per band (default 16; two bands of RAM: one drawn, one on the wire)",
         integer(o.band, 1, 4096)},
        {"--partial", nullptr, "send only what changed between frames", flag(o.partial)},
        {"--diff", "KIND", "partial strategy: prev (frame copy), rows (hash per row), bands (hash per band)",
         [&o](const char* s) { return one_of(s, {"prev", "rows", "bands"}, o.diff); }},
        {"--frames", "N", "frames to show (default 0: until Ctrl-C / SIGTERM)", integer(o.frames, 0, 100'000'000)},
        {"--pattern", nullptr, "the test pattern instead of a scene", flag(o.pattern)},
        {"--no-overlay", nullptr, "no FPS text", flag(o.no_overlay)},
        {"--stats", nullptr, "per frame: render time, wait for the wire, bytes, transfers, share of the wire limit",
         flag(o.stats)},
        {"--dry-run", nullptr, "send the same bytes to the virtual panel instead of the kernel (no device)",
         flag(o.dry_run)},
        {"-o", "FILE.png", "with --dry-run: write the glass of the last frame", text(o.output)},
        {"--help", nullptr, "this text", flag(help)},
    };
}

void print_help(const std::vector<opt>& t) {
    std::printf("usage: q3d-pi [options]\n"
                "Spin a lit scene on an SPI panel of a Raspberry Pi (spidev + libgpiod), with an FPS overlay.\n\n");
    for (const opt& x : t) {
        std::string left = std::string(x.name) + (x.metavar ? std::string(" ") + x.metavar : "");
        std::printf("  %-26s %s\n", left.c_str(), x.help);
    }
    std::printf("\nexamples:\n"
                "  q3d-pi --panel st7789 --size 240x240\n"
                "  q3d-pi --board pimoroni-displayhatmini --stats\n"
                "  q3d-pi --dry-run --frames 3 --scene teapot -o glass.png   (no device: the virtual panel)\n"
                "See docs/raspberry-pi.md for wiring, enabling SPI and permissions.\n");
}

// A board preset sets panel, size, rotation, spi and pins; options given explicitly win.
void apply_board(const board& b, options& o, const std::vector<std::string>& given) {
    auto was = [&](const char* n) {
        for (const std::string& g : given)
            if (g == n) return true;
        return false;
    };
    if (!was("--panel")) o.panel = b.panel;
    if (!was("--size")) o.width = b.width, o.height = b.height;
    if (!was("--rotation")) o.rotation = b.rotation;
    if (!was("--spi")) o.spi = b.spi;
    if (!was("--dc")) o.dc = b.dc;
    if (!was("--rst")) o.rst = b.rst;
    if (!was("--bl")) o.bl = b.bl;
    if (!was("--spi-mode")) o.spi_mode = b.spi_mode;
}

} // namespace

int fail(const std::string& what) {
    std::fprintf(stderr, "q3d-pi: %s\n", what.c_str());
    return 1;
}

int parse_options(int argc, char** argv, options& o) {
    bool help = false;
    const std::vector<opt> t = table(o, help);
    std::vector<std::string> given;
    for (int i = 1; i < argc; ++i) {
        std::string name = argv[i], value;
        const std::size_t eq = name.find('=');
        const bool inline_value = name.rfind("--", 0) == 0 && eq != std::string::npos;
        if (inline_value) value = name.substr(eq + 1), name = name.substr(0, eq);
        if (name == "-h") name = "--help";
        const opt* x = nullptr;
        for (const opt& c : t)
            if (name == c.name) x = &c;
        if (x == nullptr) return usage("unknown option " + name);
        if (x->metavar != nullptr && !inline_value) {
            if (i + 1 >= argc) return usage(name + " needs a value (" + x->metavar + ")");
            value = argv[++i];
        }
        if (x->metavar == nullptr && inline_value) return usage(name + " takes no value");
        if (!x->set(value.c_str())) return usage("bad value for " + name + ": '" + value + "' (" + x->metavar + ")");
        given.push_back(name);
    }
    if (help) {
        print_help(t);
        return 0;
    }
    if (o.board == "list") {
        print_boards();
        return 0;
    }
    if (!o.board.empty()) {
        const board* b = find_board(o.board.c_str());
        if (b == nullptr) return usage("unknown board '" + o.board + "' (q3d-pi --board list)");
        apply_board(*b, o, given);
    }
    auto was = [&](const char* n) {
        for (const std::string& g : given)
            if (g == n) return true;
        return false;
    };
    if (was("--mesh") && was("--scene")) return usage("--scene and --mesh exclude each other");
    if (was("--pattern") && (was("--scene") || was("--mesh"))) return usage("--pattern excludes --scene and --mesh");
    bool known = false;
    for (const std::string& s : q3d::sim::scene_names()) known = known || s == o.scene;
    if (!known) return usage("unknown scene '" + o.scene + "'");
    if (!o.output.empty() && !o.dry_run) return usage("-o writes the virtual panel's glass: add --dry-run");
    if (o.dc < 0) return usage("--dc must be wired: the panel tells commands from pixels by it");
    return -1;
}

} // namespace q3d::pi
