// apps/q3d-sim/cmd_panel.cpp - q3d-sim panel: drive the virtual panel through the real driver code.
//
// Renders a scene or the test pattern band by band, through ports/' driver (init, MADCTL, windows,
// optional partial updates) into the virtual panel, writes what its glass shows as a PNG and reports the
// bytes sent and their wire time. Protocol errors the panel flags are printed and fail the run.
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "render_setup.hpp"
#include "panel/panel_session.hpp"
#include "q3d/ports/panels.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

namespace q3d::sim {
namespace {

const char* examples =
    "examples:\n"
    "  q3d-sim panel --panel st7789 --pattern -o st7789.png\n"
    "  q3d-sim panel --panel st7789 --size 135x240 --rotation 1 --pattern --fault offset -o offset.png\n"
    "  q3d-sim panel --panel ili9341 --scene teapot --partial --frames 30 --spi-hz 40000000\n"
    "  q3d-sim panel --list\n"
    "\nWire time: pixel bytes at --spi-hz, command and parameter bytes at min(--spi-hz, 10 MHz), as the\n"
    "Linux transport sends them. --fault shows a deliberate mistake: bgr, invert, offset, rotation.\n";

std::vector<std::string> controller_names() {
    std::vector<std::string> names;
    for (const ports::panel_config* c : ports::builtin_panels)
        if (names.empty() || names.back() != c->controller) names.push_back(c->controller);
    return names;
}

void print_list() {
    std::printf("controller  size     COLMOD  INVON  offsets x/y by rotation 0..3\n");
    for (const ports::panel_config* c : ports::builtin_panels) {
        std::printf("%-10s  %-7s  0x%02X    %-5s ", c->controller, c->variant, c->colmod, c->invert ? "yes" : "no");
        for (const ports::xy_offset& o : c->offsets) std::printf(" %u/%u", o.x, o.y);
        std::printf("\n");
    }
}

std::string with_commas(std::uint64_t v) {
    std::string s = std::to_string(v);
    for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
    return s;
}

void print_frame(const char* what, const ports::wire_stats& s, double spi_hz) {
    const double ms = wire_seconds(s, spi_hz) * 1e3;
    std::printf("%s: %s bytes (%s pixel, %s command, %u windows), %.2f ms on the wire\n", what,
                with_commas(s.total()).c_str(), with_commas(s.pixel_bytes).c_str(),
                with_commas(s.commands + s.param_bytes).c_str(), s.windows, ms);
}

} // namespace

int cmd_panel(int argc, char** argv) {
    arg_parser p("panel", "Drive the virtual panel through the real driver and write what its glass shows.");
    std::string panel_name = "st7789", scene, out = "panel.png", fault_word = "none", diff_word = "prev";
    int w = 0, h = 0, rotation = 0, frames = 1, band = 16;
    std::uint32_t spi_hz = 62'500'000;
    bool pattern = false, partial = false, mirror = false, list = false;
    p.choice_option("--panel", controller_names(), "the controller", &panel_name);
    p.size_option("--size", "the glass size in either orientation (omitted: the controller's first variant)", &w, &h,
                  4096);
    p.int_option("--rotation", "R", "quarter turns clockwise", &rotation, 0, 3);
    p.flag("--mirror", "mirror the image horizontally", &mirror);
    p.choice_option("--scene", scene_names(), "render a built-in scene (see q3d-sim render --help)", &scene);
    render_request camera;
    add_camera_options(p, camera);
    p.flag("--pattern", "the test pattern (the default without --scene)", &pattern);
    p.flag("--partial", "send only what changed between frames", &partial);
    p.choice_option("--diff", {"prev", "rows", "bands"},
                    "partial strategy: a previous-frame copy, a hash per row, or a hash per band", &diff_word);
    p.int_option("--frames", "N", "frames to send (a turntable for scenes, a counter for the pattern)", &frames, 1,
                 1000);
    p.int_option("--band", "LINES", "rows per band", &band, 1, 4096);
    p.uint_option("--spi-hz", "HZ", "SPI clock for the wire time", &spi_hz);
    p.choice_option("--fault", {"none", "bgr", "invert", "offset", "rotation"}, "show a configuration mistake",
                    &fault_word);
    p.string_option("--output", "FILE.png", "the glass image of the last frame", &out, 'o');
    p.flag("--list", "list the controllers and variants, then exit", &list);
    p.epilog(examples);
    if (auto stop = p.parse(argc, argv)) return *stop;
    if (list) {
        print_list();
        return 0;
    }
    if (!scene.empty() && pattern) return p.usage_error("--scene and --pattern exclude each other");
    if (spi_hz == 0) return p.usage_error("--spi-hz must be positive");
    if (const int rc = check_render_request(p, camera); rc >= 0) return rc;

    const ports::panel_config* cfg = ports::find_panel(panel_name.c_str(), w, h);
    if (cfg == nullptr)
        return p.usage_error("no " + panel_name + " variant of " + std::to_string(w) + "x" + std::to_string(h) +
                             " (see --list)");
    session_options opt;
    opt.panel = cfg;
    opt.orient = {static_cast<std::uint8_t>(rotation), mirror};
    opt.band_lines = band;
    opt.diff = partial ? diff_mode_named(diff_word) : diff_mode::full;
    parse_misconfig(fault_word, opt.fault);
    if (opt.fault == panel_misconfig::offset && cfg->offsets[rotation].x == 0 && cfg->offsets[rotation].y == 0)
        warn(std::string("--fault offset: ") + cfg->controller + " " + cfg->variant + " has no offset in rotation " +
             std::to_string(rotation) + ", so the glass is unchanged; try --panel st7789 --size 135x240");

    panel_session session;
    std::string err;
    if (!session.open(opt, err)) return fail(err);
    const double hz = double(spi_hz);
    if (!p.quiet()) {
        std::printf("%s %s, rotation %d%s, %dx%d, %d bytes/pixel, bands of %d rows\n", cfg->controller, cfg->variant,
                    rotation, mirror ? " mirrored" : "", session.width(), session.height(), cfg->bytes_per_pixel(),
                    band);
        print_frame("init", session.init_stats(), hz);
    }

    host_mesh mesh;
    render_options ropt;
    if (!scene.empty()) {
        if (!make_scene_mesh(scene, 1, mesh, err)) return fail(err);
        ropt.width = session.width();
        ropt.height = session.height();
        // Rendered in the panel's own format: an 18-bit panel gets 6 bits per channel, not RGB565's 5.
        ropt.format = cfg->bytes_per_pixel() == 3 ? pixel_format::rgb666 : pixel_format::rgb565;
        const render_options cam = to_render_options(camera, mesh);
        ropt.camera = cam.camera;
    }
    bool warned_blank = false;
    std::uint64_t later_bytes = 0;
    double later_seconds = 0;
    for (int f = 0; f < frames; ++f) {
        ports::wire_stats sent;
        bool ok;
        if (!scene.empty()) {
            image_rgb img;
            ropt.turn = static_cast<std::uint16_t>((65536u / 90u) * unsigned(f));  // 4 degrees per frame
            ok = render(mesh, ropt, img, err) && session.send_frame(img, sent, err);
            if (ok && !warned_blank) warned_blank = warn_blank("frame " + std::to_string(f + 1), mesh, ropt, img);
        } else {
            const std::string note = frames > 1 ? "frame " + std::to_string(f + 1) : std::string();
            ok = session.send_pattern(frames > 1 ? note.c_str() : nullptr, sent, err);
        }
        if (!ok) return fail(err);
        if (f > 0) {
            later_bytes += sent.total();
            later_seconds += wire_seconds(sent, hz);
        }
        if (!p.quiet() && (f == 0 || frames <= 5)) print_frame(("frame " + std::to_string(f + 1)).c_str(), sent, hz);
    }
    if (!p.quiet() && frames > 1) {
        const double full = double(session.width()) * session.height() * cfg->bytes_per_pixel();
        const double mean = double(later_bytes) / (frames - 1), ms = later_seconds * 1e3 / (frames - 1);
        std::printf("frames 2..%d: mean %s bytes/frame (%.1f%% of a full frame), %.2f ms on the wire (%.0f fps limit)%s\n",
                    frames, with_commas(std::uint64_t(mean + 0.5)).c_str(), 100.0 * mean / full, ms,
                    ms > 0 ? 1000.0 / ms : 0.0,
                    partial ? (", diff RAM " + with_commas(session.diff_ram_bytes()) + " bytes").c_str() : "");
    }
    if (!p.quiet()) std::printf("at %.1f MHz (commands at %.1f MHz)\n", hz / 1e6, (hz < 10e6 ? hz : 10e6) / 1e6);

    virtual_panel& vp = session.panel();
    vp.end_of_stream();
    if (!write_png(out, vp.glass(), err)) return fail(out + ": " + err);
    if (!p.quiet()) std::printf("%s: the glass, %dx%d\n", out.c_str(), vp.model().glass_w, vp.model().glass_h);
    if (!vp.errors().empty()) {
        for (const panel_error& e : vp.errors())
            std::fprintf(stderr, "q3d-sim: panel protocol error at byte %zu: %s: %s\n", e.at_byte, to_string(e.kind),
                         e.what.c_str());
        return 1;
    }
    return 0;
}

} // namespace q3d::sim
