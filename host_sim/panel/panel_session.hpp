// host_sim/panel/panel_session.hpp - a panel on the host: the real driver (ports/) talking to the
// virtual panel, fed frames band by band, with or without partial updates, optionally with a
// deliberate configuration fault (to show users what each mistake looks like). q3d-sim panel uses it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "image/image.hpp"
#include "panel/diff_state.hpp"
#include "panel/panel_bus.hpp"
#include "panel/virtual_panel.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/panel_config.hpp"

namespace q3d::sim {

// What a deliberately wrong configuration looks like on the glass.
enum class panel_misconfig {
    none,
    bgr,       // the BGR bit flipped in every rotation
    invert,    // INVON/INVOFF the wrong way round
    offset,    // the memory offsets forgotten (all zero)
    rotation,  // the MADCTL (and offsets) of the opposite rotation: upside down
};
// "none", "bgr", "invert", "offset", "rotation"; false for any other word.
bool parse_misconfig(const std::string& word, panel_misconfig& out);

struct session_options {
    const ports::panel_config* panel = nullptr;
    ports::orientation orient{};
    int band_lines = 16;
    diff_mode diff = diff_mode::full;
    panel_misconfig fault = panel_misconfig::none;
};

class panel_session {
public:
    panel_session();
    ~panel_session();
    panel_session(const panel_session&) = delete;
    panel_session& operator=(const panel_session&) = delete;

    // Build the model, init the driver. False + err for an unknown model or a driver failure.
    bool open(const session_options& opt, std::string& err);

    // One logical frame (width() x height(), colours truncated to the panel's format) band by band.
    // `sent` receives the bytes this frame put on the wire.
    bool send_frame(const image_rgb& frame, ports::wire_stats& sent, std::string& err);
    // The test pattern (ports/test_pattern.hpp) with an optional note, drawn band by band.
    bool send_pattern(const char* note, ports::wire_stats& sent, std::string& err);

    [[nodiscard]] int width() const;
    [[nodiscard]] int height() const;
    [[nodiscard]] const ports::wire_stats& init_stats() const { return init_stats_; }
    [[nodiscard]] virtual_panel& panel() { return *panel_; }
    [[nodiscard]] const ports::panel_config& config() const { return cfg_; }
    // Bytes of RAM the chosen diff keeps between frames (0 for full updates).
    [[nodiscard]] std::size_t diff_ram_bytes() const;

private:
    struct state;
    template <class F, class Draw>
    bool send(Draw&& draw, ports::wire_stats& sent, std::string& err);

    ports::panel_config cfg_{};
    session_options opt_{};
    std::unique_ptr<virtual_panel> panel_;
    std::unique_ptr<panel_bus> bus_;
    std::unique_ptr<ports::panel_driver<panel_bus>> drv_;
    std::unique_ptr<state> st_;
    ports::wire_stats init_stats_{};
};

// What the driver sent between two readings of its counters.
inline ports::wire_stats wire_stats_between(const ports::wire_stats& before, const ports::wire_stats& after) {
    ports::wire_stats d;
    d.commands = after.commands - before.commands;
    d.param_bytes = after.param_bytes - before.param_bytes;
    d.pixel_bytes = after.pixel_bytes - before.pixel_bytes;
    d.windows = after.windows - before.windows;
    return d;
}

// Seconds on the wire: pixels at spi_hz, commands and parameters at min(spi_hz, cmd_hz).
double wire_seconds(const ports::wire_stats& s, double spi_hz, double cmd_hz = 10e6);

} // namespace q3d::sim
