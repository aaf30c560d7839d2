// apps/q3d-pi/wires.cpp - see wires.hpp.
#include "wires.hpp"

#include "panel/panel_bus.hpp"
#include "panel/panel_model.hpp"
#include "panel/virtual_panel.hpp"
#include "q3d/ports/linux/gpiod_lines.hpp"
#include "q3d/ports/linux/spidev_bus.hpp"

namespace q3d::pi {
namespace {

class kernel_wire final : public wire {
public:
    kernel_wire() : spi_(ports::linux_io::real_sys(), gpio_.ops()), adapter_(spi_) {}
    ~kernel_wire() override { close(); }

    bool open(const options& o, std::string& err) {
        ports::linux_io::gpio_pins pins;
        if (!o.chip.empty()) pins.chip = o.chip.c_str();
        pins.dc = o.dc;
        pins.reset = o.rst;
        pins.backlight = o.bl;
        if (gpio_.open(pins) != status::ok) {
            err = gpio_.error();
            return false;
        }
        ports::linux_io::spidev_config cfg;
        cfg.device = o.spi.c_str();
        cfg.pixel_hz = o.hz;
        cfg.mode = static_cast<std::uint8_t>(o.spi_mode);
        if (spi_.open(cfg) != status::ok) {
            err = spi_.error();
            close();
            return false;
        }
        return true;
    }
    ports::bus_interface& bus() override { return adapter_; }
    std::string error() const override { return spi_.error(); }
    std::uint64_t messages() const override { return spi_.messages_sent(); }
    void close() override {
        gpio_.close();
        spi_.close();
    }

private:
    ports::linux_io::gpiod_lines gpio_;
    ports::linux_io::spidev_bus spi_;
    ports::bus_adapter<ports::linux_io::spidev_bus> adapter_;
};

// Counts the calls that would be transfers on a real wire.
class counting_panel_bus : public sim::panel_bus {
public:
    using sim::panel_bus::panel_bus;
    status command(std::uint8_t c, const std::uint8_t* p, std::size_t n) {
        ++calls_;
        return sim::panel_bus::command(c, p, n);
    }
    status pixels(const std::uint8_t* b, std::size_t n) {
        ++calls_;
        return sim::panel_bus::pixels(b, n);
    }
    std::uint64_t calls_ = 0;
};

class virtual_wire final : public wire {
public:
    explicit virtual_wire(const sim::panel_model& m) : panel_(m), bus_(panel_), adapter_(bus_) {}
    ports::bus_interface& bus() override { return adapter_; }
    std::string error() const override { return panel_.error_report(); }
    std::uint64_t messages() const override { return bus_.calls_; }
    void close() override {}
    sim::virtual_panel* panel() override { return &panel_; }

private:
    sim::virtual_panel panel_;
    counting_panel_bus bus_;
    ports::bus_adapter<counting_panel_bus> adapter_;
};

} // namespace

std::unique_ptr<wire> open_kernel_wire(const options& o, std::string& err) {
    auto w = std::make_unique<kernel_wire>();
    if (!w->open(o, err)) return nullptr;
    return w;
}

std::unique_ptr<wire> open_virtual_wire(const ports::panel_config& cfg, std::string& err) {
    const sim::panel_model* m = sim::find_panel_model(cfg.controller, cfg.width, cfg.height);
    if (m == nullptr) {
        err = std::string("no virtual panel model for ") + cfg.controller + " " + cfg.variant;
        return nullptr;
    }
    return std::make_unique<virtual_wire>(*m);
}

} // namespace q3d::pi
