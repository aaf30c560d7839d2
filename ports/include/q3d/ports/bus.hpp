// q3d/ports/bus.hpp - the bus contract every panel transport implements (spidev, MCU HAL, mock, host).
//
// A bus B is anything with these members (checked by `static_assert(q3d::ports::is_bus_v<B>)`):
//
//     status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n);
//         One MIPI DCS command: `cmd` with DC low, then its n parameter bytes with DC high (params may be
//         null when n == 0). Transports may clock commands slower than pixels (Linux: <= 10 MHz).
//     status pixels(const std::uint8_t* bytes, std::size_t n);
//         Pixel bytes with DC high, continuing the last RAMWR. Any n: the transport splits the stream into
//         the chunks it can send (spidev bufsiz, a DMA limit, a FIFO), the driver never needs to know.
//     status set_reset(bool asserted);
//         Drive the RESET line (asserted = electrically low). `status::unsupported` when the board has no
//         reset line: the driver then relies on SWRESET alone and waits longer.
//     status set_backlight(std::uint8_t level);
//         0 = off .. 255 = full; on/off-only transports treat any level > 0 as on. `unsupported` if none.
//     void delay_ms(std::uint32_t ms);
//         Block for at least ms milliseconds (the virtual panel counts these to check reset timing).
//
// Optional: `status wait_te(std::uint32_t timeout_ms)` waits for the tearing-effect line's rising edge;
// the driver uses it when present (detected with has_wait_te_v).
//
// Two ways to use the contract: templates (the driver is `panel_driver<Bus>`, zero overhead, what firmware
// wants) or the small abstract class `bus_interface` (no RTTI needed; `bus_adapter<B>` wraps any bus) when
// the transport is chosen at run time, as q3d-sim does. No member allocates; no member throws.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/status.hpp"

namespace q3d::ports {

template <class B, class = void>
struct is_bus : std::false_type {};

template <class B>
struct is_bus<B, std::void_t<
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().command(std::uint8_t{}, static_cast<const std::uint8_t*>(nullptr), std::size_t{})), status>>,
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().pixels(static_cast<const std::uint8_t*>(nullptr), std::size_t{})), status>>,
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().set_reset(true)), status>>,
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().set_backlight(std::uint8_t{})), status>>,
    decltype(std::declval<B&>().delay_ms(std::uint32_t{}))>> : std::true_type {};

template <class B>
inline constexpr bool is_bus_v = is_bus<B>::value;

template <class B, class = void>
struct has_wait_te : std::false_type {};
template <class B>
struct has_wait_te<B, std::void_t<decltype(std::declval<B&>().wait_te(std::uint32_t{}))>> : std::true_type {};
template <class B>
inline constexpr bool has_wait_te_v = has_wait_te<B>::value;

// The same contract as an abstract class, for transports picked at run time.
class bus_interface {
public:
    [[nodiscard]] virtual status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) = 0;
    [[nodiscard]] virtual status pixels(const std::uint8_t* bytes, std::size_t n) = 0;
    [[nodiscard]] virtual status set_reset(bool asserted) = 0;
    [[nodiscard]] virtual status set_backlight(std::uint8_t level) = 0;
    virtual void delay_ms(std::uint32_t ms) = 0;
    [[nodiscard]] virtual status wait_te(std::uint32_t) { return status::unsupported; }

protected:
    bus_interface() = default;
    bus_interface(const bus_interface&) = default;
    bus_interface& operator=(const bus_interface&) = default;
    ~bus_interface() = default;  // not deleted through a base pointer: no virtual destructor needed
};

static_assert(is_bus_v<bus_interface>);

// Wraps a concrete bus (held by reference) as a bus_interface.
template <class B>
class bus_adapter final : public bus_interface {
    static_assert(is_bus_v<B>, "B does not satisfy the bus contract (see q3d/ports/bus.hpp)");

public:
    explicit bus_adapter(B& bus) : bus_(bus) {}
    status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) override {
        return bus_.command(cmd, params, n);
    }
    status pixels(const std::uint8_t* bytes, std::size_t n) override { return bus_.pixels(bytes, n); }
    status set_reset(bool asserted) override { return bus_.set_reset(asserted); }
    status set_backlight(std::uint8_t level) override { return bus_.set_backlight(level); }
    void delay_ms(std::uint32_t ms) override { bus_.delay_ms(ms); }
    status wait_te(std::uint32_t timeout_ms) override {
        if constexpr (has_wait_te_v<B>) {
            return bus_.wait_te(timeout_ms);
        } else {
            (void)timeout_ms;
            return status::unsupported;
        }
    }

private:
    B& bus_;
};

} // namespace q3d::ports
