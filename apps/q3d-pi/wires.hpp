// apps/q3d-pi/wires.hpp - where q3d-pi's bytes go: the kernel (spidev + libgpiod lines) or, with
// --dry-run, the virtual panel (host_sim/panel/), both behind one bus_interface.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "options.hpp"
#include "q3d/ports/bus.hpp"
#include "q3d/ports/panel_config.hpp"

namespace q3d::sim {
class virtual_panel;
}

namespace q3d::pi {

class wire {
public:
    virtual ~wire() = default;
    virtual ports::bus_interface& bus() = 0;
    // The transport's one-line explanation of its last failure ("" when none).
    [[nodiscard]] virtual std::string error() const = 0;
    // SPI messages (ioctls) so far; the virtual panel counts bus calls.
    [[nodiscard]] virtual std::uint64_t messages() const = 0;
    // Release the GPIO lines, then close the device. Idempotent.
    virtual void close() = 0;
    // The virtual panel behind a dry run; null for the kernel.
    virtual sim::virtual_panel* panel() { return nullptr; }
};

// Opens the lines and the device; null + err (naming the device or line and the fix) on failure, with
// everything opened so far closed again.
std::unique_ptr<wire> open_kernel_wire(const options& o, std::string& err);
std::unique_ptr<wire> open_virtual_wire(const ports::panel_config& cfg, std::string& err);

} // namespace q3d::pi
