// q3d/ports/async_bus.hpp - the asynchronous bus contract: start a pixel transfer, render the next band
// while it is on the wire, wait for it (what DMA-driven firmware and a sending thread on Linux do).
//
// An asynchronous bus A is a bus (bus.hpp, every member there keeps its blocking meaning) plus
// (checked by `static_assert(q3d::ports::is_async_bus_v<A>)`):
//
//     status start_pixels(const std::uint8_t* bytes, std::size_t n);
//         Pixel bytes with DC high, continuing the last RAMWR, like pixels(), but it returns as soon as
//         the transfer is started (DMA armed, handed to a thread). The bytes are read while in flight:
//         the caller keeps them alive and unchanged until wait() returns. Any n, chunked as pixels().
//         A status other than ok means nothing was started (a failure of an earlier transfer that was
//         not yet collected by wait() is returned here too).
//     status wait();
//         Block until no transfer is in flight; the first failure of the transfers since the last
//         wait() (ok when none failed or none was started). Cheap when idle.
//
// Rules every asynchronous bus keeps, so the driver and the band loop need no more than this:
//   - At most one transfer in flight: start_pixels() on a busy bus waits for the one in flight first.
//   - command(), pixels(), set_reset(), set_backlight(), delay_ms() (and wait_te()) wait for the
//     transfer in flight before they touch DC or the wire, so bytes never reorder or overlap.
// The driver uses start_pixels() only after `panel_driver::set_async(true)` and only for bytes that are
// the caller's own memory (a band or a frame in the wire format); converted pixels and fills go
// through pixels(). Double-buffered bands over this contract: band_sink.hpp (render_bands_double).
// Implementations: mock/dma_bus.hpp (a DMA model recording the overlap), linux/threaded_bus.hpp (a
// sending thread); an MCU's DMA fits the same two calls (docs/porting.md).
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/ports/bus.hpp"

namespace q3d::ports {

template <class B, class = void>
struct is_async_bus : std::false_type {};

template <class B>
struct is_async_bus<B, std::void_t<
    std::enable_if_t<is_bus_v<B>>,
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().start_pixels(static_cast<const std::uint8_t*>(nullptr), std::size_t{})), status>>,
    std::enable_if_t<std::is_same_v<decltype(std::declval<B&>().wait()), status>>>> : std::true_type {};

template <class B>
inline constexpr bool is_async_bus_v = is_async_bus<B>::value;

} // namespace q3d::ports
