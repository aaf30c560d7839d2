// host_sim/panel/panel_bus.hpp - the bus contract on the host: every byte goes into a virtual_panel.
//
// panel_driver<panel_bus> is the real driver code talking to the model, so what the model shows is what
// the driver would put on a real glass. replay() feeds a recording_bus log (or a hand-made stream in
// the same encoding) to a panel.
#pragma once
#include <cstddef>
#include <cstdint>

#include "panel/virtual_panel.hpp"
#include "q3d/ports/bus.hpp"

namespace q3d::sim {

class panel_bus {
public:
    explicit panel_bus(virtual_panel& panel) : panel_(panel) {}

    q3d::status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
        if (n != 0 && params == nullptr) return q3d::status::bad_argument;
        panel_.command(cmd);
        panel_.data(params, n);
        return q3d::status::ok;
    }
    q3d::status pixels(const std::uint8_t* bytes, std::size_t n) {
        if (n != 0 && bytes == nullptr) return q3d::status::bad_argument;
        panel_.data(bytes, n);
        return q3d::status::ok;
    }
    q3d::status set_reset(bool asserted) {
        panel_.reset_line(asserted);
        return q3d::status::ok;
    }
    q3d::status set_backlight(std::uint8_t level) {
        panel_.backlight(level);
        return q3d::status::ok;
    }
    void delay_ms(std::uint32_t ms) {
        panel_.elapse_ms(ms);
        total_delay_ms_ += ms;
    }
    [[nodiscard]] std::uint64_t total_delay_ms() const { return total_delay_ms_; }

private:
    virtual_panel& panel_;
    std::uint64_t total_delay_ms_ = 0;
};

static_assert(q3d::ports::is_bus_v<panel_bus>);

// Feed a log in recording_bus encoding (0x00bb data, 0x10bb command, 0x200r reset, 0x30ll backlight,
// 0x4mmm delay) to the panel, then end_of_stream().
inline void replay(virtual_panel& panel, const std::uint16_t* log, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint16_t e = log[i];
        const auto v = static_cast<std::uint8_t>(e & 0xFFu);
        switch (e & 0xF000u) {
        case 0x0000: panel.data(v); break;
        case 0x1000: panel.command(v); break;
        case 0x2000: panel.reset_line((e & 1u) != 0); break;
        case 0x3000: panel.backlight(v); break;
        default: panel.elapse_ms(e & 0xFFFu); break;  // 0x4mmm
        }
    }
    panel.end_of_stream();
}

} // namespace q3d::sim
