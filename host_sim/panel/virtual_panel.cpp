// host_sim/panel/virtual_panel.cpp - the controller state machine (see virtual_panel.hpp).
#include "panel/virtual_panel.hpp"

#include <cstdio>

namespace q3d::sim {
namespace {

constexpr std::uint8_t ramwr = 0x2C;

// The MIPI DCS commands all the modelled controllers share, with their parameter counts.
constexpr command_arity dcs_commands[] = {
    {0x00, 0, 0}, {0x01, 0, 0}, {0x10, 0, 0}, {0x11, 0, 0}, {0x12, 0, 0}, {0x13, 0, 0}, {0x20, 0, 0},
    {0x21, 0, 0}, {0x26, 1, 1}, {0x28, 0, 0}, {0x29, 0, 0}, {0x2A, 4, 4}, {0x2B, 4, 4}, {0x34, 0, 0},
    {0x35, 1, 1}, {0x36, 1, 1}, {0x37, 2, 2}, {0x38, 0, 0}, {0x39, 0, 0}, {0x3A, 1, 1},
};

const command_arity* find_dcs(std::uint8_t cmd) {
    for (const command_arity& a : dcs_commands)
        if (a.cmd == cmd) return &a;
    return nullptr;
}

int colmod_bpp(std::uint8_t v) {
    switch (v & 0x07u) {
    case 5: return 2;
    case 6: return 3;
    default: return 0;
    }
}

rgb8 noise(std::size_t i) {
    std::uint32_t h = static_cast<std::uint32_t>(i) * 2654435761u;
    h ^= h >> 15;
    return {static_cast<std::uint8_t>(h), static_cast<std::uint8_t>(h >> 8), static_cast<std::uint8_t>(h >> 16)};
}

std::string hex(std::uint8_t v) {
    char b[8];
    std::snprintf(b, sizeof b, "0x%02X", v);
    return b;
}

} // namespace

const char* to_string(panel_fault f) {
    switch (f) {
    case panel_fault::pixel_before_window: return "pixel data before the window was set";
    case panel_fault::write_before_sleep_out: return "pixel data before sleep-out";
    case panel_fault::write_while_display_off: return "pixel data while the display is off";
    case panel_fault::bad_param_count: return "wrong parameter count";
    case panel_fault::bad_pixel_length: return "pixel data not a multiple of the pixel size";
    case panel_fault::unknown_command: return "unknown command";
    case panel_fault::too_soon: return "command inside a settle time";
    case panel_fault::window_out_of_range: return "window out of range";
    case panel_fault::unsupported_colmod: return "unsupported pixel format";
    case panel_fault::locked_register: return "vendor register before unlock";
    case panel_fault::bytes_during_reset: return "bytes while RESET is low";
    case panel_fault::data_without_command: return "data before any command";
    }
    return "unknown fault";
}

virtual_panel::virtual_panel(const panel_model& model) : model_(model) {
    mem_.resize(static_cast<std::size_t>(model_.mem_cols) * static_cast<std::size_t>(model_.mem_rows));
    for (std::size_t i = 0; i < mem_.size(); ++i) mem_[i] = noise(i);
    soft_reset();
}

void virtual_panel::fail(panel_fault f, std::string what) { errors_.push_back({f, byte_index_, std::move(what)}); }

bool virtual_panel::has_error(panel_fault f) const {
    for (const panel_error& e : errors_)
        if (e.kind == f) return true;
    return false;
}

std::string virtual_panel::error_report() const {
    std::string out;
    for (const panel_error& e : errors_)
        out += "byte " + std::to_string(e.at_byte) + ": " + to_string(e.kind) + ": " + e.what + "\n";
    return out;
}

const command_arity* virtual_panel::arity(std::uint8_t cmd) const {
    if (const command_arity* a = find_dcs(cmd)) return a;
    for (const command_arity& a : model_.vendor)
        if (a.cmd == cmd) return &a;
    return nullptr;
}

int virtual_panel::logical_cols() const { return (madctl_ & 0x20u) ? model_.mem_rows : model_.mem_cols; }
int virtual_panel::logical_rows() const { return (madctl_ & 0x20u) ? model_.mem_cols : model_.mem_rows; }

void virtual_panel::soft_reset() {
    sleeping_ = true;
    display_on_ = false;
    inversion_ = false;
    madctl_ = 0;
    bpp_ = 3;
    caset_seen_ = raset_seen_ = unlock1_ = unlock2_ = false;
    xs_ = ys_ = 0;
    xe_ = model_.mem_cols - 1;
    ye_ = model_.mem_rows - 1;
}

void virtual_panel::reset_line(bool asserted) {
    if (asserted && !in_reset_) {
        finish_command();
        have_cmd_ = false;
        soft_reset();
    }
    if (!asserted && in_reset_) since_reset_release_ = 0;
    in_reset_ = asserted;
}

void virtual_panel::elapse_ms(std::uint32_t ms) {
    since_reset_release_ += ms;
    since_swreset_ += ms;
    since_slpout_ += ms;
    since_slpin_ += ms;
}

void virtual_panel::check_settled(std::uint8_t cmd) {
    if (since_reset_release_ < 120)
        fail(panel_fault::too_soon, hex(cmd) + " " + std::to_string(since_reset_release_) +
                                        " ms after RESET was released (needs 120 ms)");
    else if (since_swreset_ < 5)
        fail(panel_fault::too_soon, hex(cmd) + " " + std::to_string(since_swreset_) + " ms after SWRESET (needs 5 ms)");
    else if (since_slpout_ < 5)
        fail(panel_fault::too_soon, hex(cmd) + " " + std::to_string(since_slpout_) + " ms after SLPOUT (needs 5 ms)");
    if (cmd == 0x10 && since_slpout_ < 120)
        fail(panel_fault::too_soon, "SLPIN " + std::to_string(since_slpout_) + " ms after SLPOUT (needs 120 ms)");
    if (cmd == 0x11 && since_slpin_ < 120)
        fail(panel_fault::too_soon, "SLPOUT " + std::to_string(since_slpin_) + " ms after SLPIN (needs 120 ms)");
}

void virtual_panel::command(std::uint8_t cmd) {
    if (in_reset_) {
        fail(panel_fault::bytes_during_reset, "command " + hex(cmd));
        ++byte_index_;
        return;
    }
    finish_command();
    begin_command(cmd);
    ++byte_index_;
}

void virtual_panel::begin_command(std::uint8_t cmd) {
    check_settled(cmd);
    have_cmd_ = true;
    cmd_ = cmd;
    cmd_at_ = byte_index_;
    params_.clear();
    const bool standard = find_dcs(cmd) != nullptr || cmd == ramwr;
    if (!standard && arity(cmd) == nullptr) fail(panel_fault::unknown_command, hex(cmd));
    if (!standard && model_.needs_unlock && cmd != 0xFE && cmd != 0xEF && !(unlock1_ && unlock2_))
        fail(panel_fault::locked_register, hex(cmd) + " sent before 0xFE, 0xEF");
    switch (cmd) {
    case 0x01: soft_reset(); since_swreset_ = 0; break;
    case 0x10: sleeping_ = true; since_slpin_ = 0; break;
    case 0x11: sleeping_ = false; since_slpout_ = 0; break;
    case 0x20: inversion_ = false; break;
    case 0x21: inversion_ = true; break;
    case 0x28: display_on_ = false; break;
    case 0x29: display_on_ = true; break;
    case 0xFE: unlock1_ = true; break;
    case 0xEF: unlock2_ = unlock1_; break;
    case ramwr:
        ramwr_started_ = false;
        ramwr_bytes_ = 0;
        px_fill_ = 0;
        break;
    default: break;
    }
}

void virtual_panel::finish_command() {
    if (!have_cmd_) return;
    if (cmd_ == ramwr) {
        if (ramwr_bytes_ % static_cast<std::size_t>(bpp_) != 0)
            fail(panel_fault::bad_pixel_length, "RAMWR at byte " + std::to_string(cmd_at_) + " carried " +
                                                    std::to_string(ramwr_bytes_) + " bytes, not a multiple of " +
                                                    std::to_string(bpp_));
    } else if (const command_arity* a = arity(cmd_)) {
        if (params_.size() < a->min_params || params_.size() > a->max_params)
            fail(panel_fault::bad_param_count, hex(cmd_) + " at byte " + std::to_string(cmd_at_) + " got " +
                                                   std::to_string(params_.size()) + " parameter bytes, takes " +
                                                   std::to_string(a->min_params));
        else
            apply_params();
    }
    have_cmd_ = false;
}

void virtual_panel::apply_params() {
    const auto word = [&](std::size_t i) { return (params_[i] << 8) | params_[i + 1]; };
    switch (cmd_) {
    case 0x2A: xs_ = word(0); xe_ = word(2); caset_seen_ = true; break;
    case 0x2B: ys_ = word(0); ye_ = word(2); raset_seen_ = true; break;
    case 0x36: madctl_ = params_[0]; break;
    case 0x3A: {
        const int b = colmod_bpp(params_[0]);
        if (b == 0) {
            fail(panel_fault::unsupported_colmod, "COLMOD " + hex(params_[0]));
        } else if (b == 2 && !model_.spi_16bpp) {
            fail(panel_fault::unsupported_colmod, model_.controller + " takes only 18 bpp over SPI (COLMOD 0x66)");
        } else {
            bpp_ = b;
        }
        break;
    }
    default: break;
    }
}

void virtual_panel::data(const std::uint8_t* bytes, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++byte_index_) {
        if (in_reset_) {
            if (i == 0) fail(panel_fault::bytes_during_reset, std::to_string(n) + " data bytes");
            continue;
        }
        if (!have_cmd_) {
            if (i == 0 || errors_.empty() || errors_.back().kind != panel_fault::data_without_command)
                fail(panel_fault::data_without_command, "data byte " + hex(bytes[i]));
            continue;
        }
        if (cmd_ == ramwr) {
            pixel_byte(bytes[i]);
        } else {
            params_.push_back(bytes[i]);
        }
    }
}

void virtual_panel::start_pixels() {
    ramwr_started_ = true;
    if (!caset_seen_ || !raset_seen_)
        fail(panel_fault::pixel_before_window, std::string("RAMWR data without ") +
                                                   (caset_seen_ ? "RASET" : raset_seen_ ? "CASET" : "CASET and RASET"));
    if (sleeping_) fail(panel_fault::write_before_sleep_out, "RAMWR data while asleep");
    if (!display_on_) fail(panel_fault::write_while_display_off, "RAMWR data before DISPON");
    window_ok_ = xs_ <= xe_ && ys_ <= ye_ && xe_ < logical_cols() && ye_ < logical_rows();
    if (!window_ok_)
        fail(panel_fault::window_out_of_range, "columns " + std::to_string(xs_) + ".." + std::to_string(xe_) +
                                                   ", rows " + std::to_string(ys_) + ".." + std::to_string(ye_) +
                                                   " in a " + std::to_string(logical_cols()) + "x" +
                                                   std::to_string(logical_rows()) + " memory");
    cx_ = xs_;
    cy_ = ys_;
}

void virtual_panel::pixel_byte(std::uint8_t b) {
    if (!ramwr_started_) start_pixels();
    ++ramwr_bytes_;
    px_[px_fill_++] = b;
    if (px_fill_ < bpp_) return;
    px_fill_ = 0;
    if (window_ok_) store_pixel();
}

void virtual_panel::store_pixel() {
    rgb8 c;
    if (bpp_ == 2) {
        c = rgb565{static_cast<std::uint16_t>((px_[0] << 8) | px_[1])}.to_rgb8();
    } else {
        c = rgb666{static_cast<std::uint8_t>(px_[0] & 0xFCu), static_cast<std::uint8_t>(px_[1] & 0xFCu),
                   static_cast<std::uint8_t>(px_[2] & 0xFCu)}.to_rgb8();
    }
    int mc = cx_, mr = cy_;
    if (madctl_ & 0x20u) std::swap(mc, mr);
    if (madctl_ & 0x40u) mc = model_.mem_cols - 1 - mc;
    if (madctl_ & 0x80u) mr = model_.mem_rows - 1 - mr;
    mem_[static_cast<std::size_t>(mr) * static_cast<std::size_t>(model_.mem_cols) + static_cast<std::size_t>(mc)] = c;
    ++pixels_written_;
    if (++cx_ > xe_) {  // wrap inside the window: next row, and back to the top after the last
        cx_ = xs_;
        if (++cy_ > ye_) cy_ = ys_;
    }
}

void virtual_panel::end_of_stream() { finish_command(); }

image_rgb virtual_panel::memory() const {
    image_rgb img(model_.mem_cols, model_.mem_rows);
    img.pixels = mem_;
    return img;
}

image_rgb virtual_panel::glass() const {
    image_rgb img(model_.glass_w, model_.glass_h);
    if (sleeping_ || !display_on_ || backlight_ == 0 || in_reset_) return img;
    const bool swap_rb = ((madctl_ & 0x08u) != 0) != model_.glass_bgr;
    const bool invert = inversion_ != model_.glass_inverted;
    for (int v = 0; v < model_.glass_h; ++v) {
        for (int u = 0; u < model_.glass_w; ++u) {
            const int mc = model_.glass_col + (model_.mount_mx ? model_.glass_w - 1 - u : u);
            const int mr = model_.glass_row + (model_.mount_my ? model_.glass_h - 1 - v : v);
            rgb8 c = mem_[static_cast<std::size_t>(mr) * static_cast<std::size_t>(model_.mem_cols) + static_cast<std::size_t>(mc)];
            if (swap_rb) std::swap(c.r, c.b);
            if (invert) c = {static_cast<std::uint8_t>(255 - c.r), static_cast<std::uint8_t>(255 - c.g),
                             static_cast<std::uint8_t>(255 - c.b)};
            img.at(u, v) = c;
        }
    }
    return img;
}

} // namespace q3d::sim
