// apps/q3d-pi/run.cpp - see run.hpp.
#include "run.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "frame_source.hpp"
#include "image/image.hpp"
#include "panel/panel_session.hpp"
#include "panel/virtual_panel.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/linux/threaded_bus.hpp"
#include "q3d/ports/panels.hpp"
#include "wires.hpp"

namespace q3d::pi {
namespace {

using driver = ports::panel_driver<ports::linux_io::threaded_bus>;
using clock_type = std::chrono::steady_clock;

volatile std::sig_atomic_t stop_requested = 0;  // the program's only global: what a signal handler may touch
extern "C" void on_signal(int) { stop_requested = 1; }

void install_signals() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

double ms_since(clock_type::time_point t) {
    return std::chrono::duration<double, std::milli>(clock_type::now() - t).count();
}

std::string with_commas(std::uint64_t v) {
    std::string s = std::to_string(v);
    for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
    return s;
}

// The panel the options name, with --bgr / --invert applied; null + err listing the sizes there are.
bool resolve_panel(const options& o, ports::panel_config& out, std::string& err) {
    const ports::panel_config* c = ports::find_panel(o.panel.c_str(), o.width, o.height);
    if (c == nullptr) {
        std::string sizes;
        for (const ports::panel_config* p : ports::builtin_panels)
            if (o.panel == p->controller) sizes += (sizes.empty() ? "" : ", ") + std::string(p->variant);
        err = o.panel + " has no " + std::to_string(o.width) + "x" + std::to_string(o.height) +
              " variant: --size takes " + sizes;
        return false;
    }
    out = *c;
    if (o.bgr) out = ports::with_other_colour_order(out);
    if (o.invert) out.invert = !out.invert;
    return true;
}

struct frame_figures {
    ports::wire_stats sent{};
    double render_ms = 0, total_ms = 0, waited_ms = 0;
    std::uint64_t messages = 0;
};

struct totals {
    int frames = 0;
    std::uint64_t bytes = 0;
    double seconds = 0;
};

void print_stats(int f, const frame_figures& g, double hz) {
    const double wire_ms = sim::wire_seconds(g.sent, hz) * 1e3;
    const double share = g.total_ms > 0 ? 100.0 * wire_ms / g.total_ms : 0.0;
    std::printf("frame %d: render %.2f ms, waited %.2f ms for the wire, %s bytes in %s transfers, wire %.2f ms "
                "at %.1f MHz = %.0f%% of the frame's %.2f ms (%s-bound)\n",
                f + 1, g.render_ms, g.waited_ms, with_commas(g.sent.total()).c_str(), with_commas(g.messages).c_str(),
                wire_ms, hz / 1e6, share, g.total_ms, g.waited_ms > g.render_ms * 0.1 ? "wire" : "cpu");
}

// The overlay of frame f: measured fps on the glass; in a dry run the wire limit of the last frame (so
// the virtual glass is the same on every machine).
std::string overlay_text(const options& o, const frame_figures& last, double hz, int f) {
    if (o.no_overlay || o.pattern) return {};
    char buf[48];
    if (f == 0) return "q3d-pi";
    if (o.dry_run) {
        const double wire = sim::wire_seconds(last.sent, hz);
        std::snprintf(buf, sizeof buf, "WIRE %d FPS", wire > 0 ? int(1.0 / wire) : 0);
    } else {
        std::snprintf(buf, sizeof buf, "%.1f FPS", last.total_ms > 0 ? 1000.0 / last.total_ms : 0.0);
    }
    return buf;
}

template <class F, class Sink>
bool frame_loop(const options& o, driver& drv, ports::linux_io::threaded_bus& bus, wire& w, frame_source& src,
                Sink& sink, totals& t, std::string& err) {
    const int width = drv.width(), height = drv.height(), lines = o.band < height ? o.band : height;
    std::vector<F> a(std::size_t(width) * std::size_t(lines)), b(a.size());
    std::vector<std::uint16_t> z(a.size());
    const double hz = double(o.hz);
    frame_figures last;
    const clock_type::time_point start = clock_type::now();
    for (int f = 0; (o.frames == 0 || f < o.frames) && !stop_requested; ++f) {
        if (!src.prepare(f, err)) return false;
        src.set_overlay(overlay_text(o, last, hz, f));
        const ports::wire_stats before = drv.stats();
        const std::uint64_t waited0 = bus.waited_ns(), msgs0 = w.messages();
        frame_figures g;
        const clock_type::time_point t0 = clock_type::now();
        auto draw = [&](framebuffer<F>& band, depth_buffer* depth) {
            const clock_type::time_point d0 = clock_type::now();
            const status s = src.draw(band, depth);
            g.render_ms += ms_since(d0);
            return s;
        };
        const status s = ports::render_bands_double(width, height, lines, a.data(), b.data(), z.data(), draw, sink);
        g.total_ms = ms_since(t0);
        g.sent = sim::wire_stats_between(before, drv.stats());
        g.waited_ms = double(bus.waited_ns() - waited0) / 1e6;
        g.messages = w.messages() - msgs0;
        if (s != status::ok) {
            const std::string why = w.error();
            err = "sending frame " + std::to_string(f + 1) + " failed: " + (why.empty() ? to_string(s) : why);
            return false;
        }
        if (o.stats) print_stats(f, g, hz);
        t.frames = f + 1;
        t.bytes += g.sent.total();
        last = g;
    }
    t.seconds = ms_since(start) / 1e3;
    return true;
}

template <class F>
bool run_frames(const options& o, driver& drv, ports::linux_io::threaded_bus& bus, wire& w, frame_source& src,
                totals& t, std::string& err) {
    const sim::diff_mode mode = o.partial ? sim::diff_mode_named(o.diff) : sim::diff_mode::full;
    sim::diff_state<F> diff(mode, drv.width(), drv.height(), o.band);
    ports::band_sink<ports::linux_io::threaded_bus, sim::diff_state<F>> sink(drv, diff);
    return frame_loop<F>(o, drv, bus, w, src, sink, t, err);
}

// Display off and asleep, backlight off: each step tried even when one before failed.
void shut_down(driver& drv) {
    (void)drv.wait();
    (void)drv.display_on(false);
    (void)drv.sleep(true);
    (void)drv.set_backlight(0);
}

// The glass as the last frame left it (before the shut-down blanks it).
bool save_glass(const options& o, wire& w, std::string& err) {
    sim::virtual_panel* vp = w.panel();
    if (vp == nullptr || o.output.empty()) return true;
    if (!sim::write_png(o.output, vp->glass(), err)) {
        err = o.output + ": " + err;
        return false;
    }
    return true;
}

// After the shut-down: every byte of the run was a valid command sequence for the virtual panel.
bool check_protocol(wire& w, std::string& err) {
    sim::virtual_panel* vp = w.panel();
    if (vp == nullptr) return true;
    vp->end_of_stream();
    if (vp->errors().empty()) return true;
    err = "the virtual panel saw protocol errors:\n" + vp->error_report();
    return false;
}

} // namespace

int run(const options& o) {
    ports::panel_config cfg;
    std::string err;
    if (!resolve_panel(o, cfg, err)) return fail(err);
    frame_source src;
    const ports::orientation orient{static_cast<std::uint8_t>(o.rotation), o.mirror};
    if (!src.open(o, ports::logical_width(cfg, orient), ports::logical_height(cfg, orient), err)) return fail(err);

    std::unique_ptr<wire> w = o.dry_run ? open_virtual_wire(cfg, err) : open_kernel_wire(o, err);
    if (!w) return fail(err);
    install_signals();
    totals t;
    bool ok;
    {
        ports::linux_io::threaded_bus bus(w->bus());
        driver drv(bus, cfg);
        status s = drv.init(orient);
        if (s == status::ok) s = drv.set_backlight(255);
        if (s == status::unsupported) s = status::ok;  // no backlight line: it is on by hardware
        if (s != status::ok) {
            err = "panel init failed: " + (w->error().empty() ? std::string(to_string(s)) : w->error());
            ok = false;
        } else {
            ok = cfg.bytes_per_pixel() == 2 ? run_frames<rgb565_be>(o, drv, bus, *w, src, t, err)
                                            : run_frames<rgb666>(o, drv, bus, *w, src, t, err);  // 18-bit: its own format
        }
        if (ok) ok = save_glass(o, *w, err);
        shut_down(drv);
    }
    if (ok) ok = check_protocol(*w, err);
    w->close();
    if (!ok) return fail(err);
    std::printf("q3d-pi: %d frames in %.2f s, mean %.1f fps, %s bytes%s\n", t.frames, t.seconds,
                t.seconds > 0 ? t.frames / t.seconds : 0.0, with_commas(t.bytes).c_str(),
                o.dry_run ? " (dry run: the virtual panel)" : "");
    return 0;
}

} // namespace q3d::pi
