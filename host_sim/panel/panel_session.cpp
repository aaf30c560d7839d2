// host_sim/panel/panel_session.cpp - see panel_session.hpp.
#include "panel/panel_session.hpp"

#include <vector>

#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/partial.hpp"
#include "q3d/ports/test_pattern.hpp"

namespace q3d::sim {

bool parse_misconfig(const std::string& w, panel_misconfig& out) {
    if (w == "none") out = panel_misconfig::none;
    else if (w == "bgr") out = panel_misconfig::bgr;
    else if (w == "invert") out = panel_misconfig::invert;
    else if (w == "offset") out = panel_misconfig::offset;
    else if (w == "rotation") out = panel_misconfig::rotation;
    else return false;
    return true;
}

namespace {

ports::panel_config with_fault(ports::panel_config c, panel_misconfig f) {
    switch (f) {
    case panel_misconfig::none: break;
    case panel_misconfig::bgr:
        for (std::uint8_t& m : c.madctl) m = static_cast<std::uint8_t>(m ^ ports::dcs::madctl_bgr);
        break;
    case panel_misconfig::invert: c.invert = !c.invert; break;
    case panel_misconfig::offset:
        for (ports::xy_offset& o : c.offsets) o = {};
        break;
    case panel_misconfig::rotation: {
        const ports::panel_config good = c;
        for (int r = 0; r < 4; ++r) {
            c.madctl[r] = good.madctl[r ^ 2];
            c.offsets[r] = good.offsets[r ^ 2];
        }
        break;
    }
    }
    return c;
}

} // namespace

struct panel_session::state {
    state(diff_mode mode, int w, int h, int band_lines)
        : d16(mode, w, h, band_lines), d18(mode, w, h, band_lines),
          band16(std::size_t(w) * std::size_t(band_lines)), band18(band16.size()) {}
    diff_state<rgb565_be> d16;
    diff_state<rgb666> d18;
    std::vector<rgb565_be> band16;
    std::vector<rgb666> band18;
    template <class F>
    diff_state<F>& diff();
    template <class F>
    std::vector<F>& band();
};
template <>
diff_state<rgb565_be>& panel_session::state::diff<rgb565_be>() { return d16; }
template <>
diff_state<rgb666>& panel_session::state::diff<rgb666>() { return d18; }
template <>
std::vector<rgb565_be>& panel_session::state::band<rgb565_be>() { return band16; }
template <>
std::vector<rgb666>& panel_session::state::band<rgb666>() { return band18; }

panel_session::panel_session() = default;
panel_session::~panel_session() = default;

int panel_session::width() const { return drv_ ? drv_->width() : 0; }
int panel_session::height() const { return drv_ ? drv_->height() : 0; }

bool panel_session::open(const session_options& opt, std::string& err) {
    if (opt.panel == nullptr || opt.band_lines <= 0) {
        err = "no panel given";
        return false;
    }
    opt_ = opt;
    cfg_ = with_fault(*opt.panel, opt.fault);
    const panel_model* model = find_panel_model(cfg_.controller, cfg_.width, cfg_.height);
    if (model == nullptr) {
        err = std::string("no virtual panel model for ") + cfg_.controller + " " + cfg_.variant;
        return false;
    }
    panel_ = std::make_unique<virtual_panel>(*model);
    bus_ = std::make_unique<panel_bus>(*panel_);
    drv_ = std::make_unique<ports::panel_driver<panel_bus>>(*bus_, cfg_);
    const status s = drv_->init(opt.orient);
    init_stats_ = drv_->stats();
    if (s != status::ok) {
        err = std::string("panel init failed: ") + to_string(s);
        return false;
    }
    st_ = std::make_unique<state>(opt.diff, drv_->width(), drv_->height(), opt.band_lines);
    return true;
}

std::size_t panel_session::diff_ram_bytes() const {
    if (!st_) return 0;
    return cfg_.bytes_per_pixel() == 2 ? st_->d16.ram_bytes() : st_->d18.ram_bytes();
}

template <class F, class Draw>
bool panel_session::send(Draw&& draw, ports::wire_stats& sent, std::string& err) {
    const ports::wire_stats before = drv_->stats();
    diff_state<F>& d = st_->diff<F>();
    std::vector<F>& band = st_->band<F>();
    const int w = drv_->width(), h = drv_->height();
    auto done = [&](const framebuffer<F>& b) { return d.send_band(*drv_, b); };
    const status s = render_bands<F>(w, h, opt_.band_lines, band.data(), nullptr,
                                     [&](framebuffer<F>& b, depth_buffer*) { return draw(b); }, done);
    sent = wire_stats_between(before, drv_->stats());
    if (s != status::ok) {
        err = std::string("sending the frame failed: ") + to_string(s);
        return false;
    }
    return true;
}

bool panel_session::send_frame(const image_rgb& frame, ports::wire_stats& sent, std::string& err) {
    if (frame.width != width() || frame.height != height()) {
        err = "frame size " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " is not the panel's " +
              std::to_string(width()) + "x" + std::to_string(height());
        return false;
    }
    auto copy = [&](auto& b) {
        using F = typename std::decay_t<decltype(b)>::pixel_type;
        std::vector<F> row(std::size_t(frame.width));
        for (int y = b.bounds().y0; y < b.bounds().y1; ++y) {
            for (int x = 0; x < frame.width; ++x) {
                const rgb8 c = frame.at(x, y);
                row[std::size_t(x)] = F::from_rgb8(c.r, c.g, c.b);
            }
            b.write_span(0, y, frame.width, row.data());
        }
        return status::ok;
    };
    if (cfg_.bytes_per_pixel() == 2) return send<rgb565_be>(copy, sent, err);
    return send<rgb666>(copy, sent, err);
}

bool panel_session::send_pattern(const char* note, ports::wire_stats& sent, std::string& err) {
    const int w = width(), h = height();
    auto draw = [&](auto& b) {
        ports::draw_test_pattern(b, w, h, note);
        return status::ok;
    };
    if (cfg_.bytes_per_pixel() == 2) return send<rgb565_be>(draw, sent, err);
    return send<rgb666>(draw, sent, err);
}

double wire_seconds(const ports::wire_stats& s, double spi_hz, double cmd_hz) {
    const double slow = cmd_hz < spi_hz ? cmd_hz : spi_hz;
    return double(s.pixel_bytes) * 8.0 / spi_hz + double(s.commands + s.param_bytes) * 8.0 / slow;
}

} // namespace q3d::sim
