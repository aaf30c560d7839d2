// q3d/ports/linux/transfer_plan.hpp - how a pixel stream is cut into spidev messages.
//
// spidev copies every message through its bounce buffer of `bufsiz` bytes (module parameter, default
// 4096, read from /sys/module/spidev/parameters/bufsiz): a message whose transfers add up to more fails
// with EMSGSIZE. Recent kernels also round each transfer up to the DMA alignment inside that buffer, so
// a chunk is kept to a multiple of 128 bytes (when bufsiz >= 128). SPI_IOC_MESSAGE(N) breaks silently
// for N >= 512, so a message carries at most 511 transfers. `max_transfer` is an optional per-transfer
// limit (a controller's DMA length), 0 meaning none.
#pragma once
#include <cstddef>

namespace q3d::ports::linux_io {

inline constexpr std::size_t default_bufsiz = 4096;
inline constexpr std::size_t max_transfers_per_message = 511;
inline constexpr std::size_t dma_align = 128;

struct transfer_limits {
    std::size_t bufsiz = default_bufsiz;
    std::size_t max_transfer = 0;                             // 0: none
    std::size_t max_transfers = max_transfers_per_message;    // per message, <= 511
};

// The longest single transfer (>= 1).
[[nodiscard]] std::size_t transfer_chunk(const transfer_limits& lim);

struct message_plan {
    std::size_t transfers = 0;  // in this message
    std::size_t bytes = 0;      // in this message; all but the last transfer are transfer_chunk() long
};

// The next message for `remaining` bytes (remaining > 0): as many whole chunks as fit in bufsiz (each
// counted at its DMA-aligned length) and in max_transfers, the last one possibly short.
[[nodiscard]] message_plan plan_message(std::size_t remaining, const transfer_limits& lim);

// Messages needed for n bytes (what a frame costs in ioctls).
[[nodiscard]] std::size_t count_messages(std::size_t n, const transfer_limits& lim);

// Parse the bufsiz file's text ("4096\n"); default_bufsiz when it is not a positive number.
[[nodiscard]] std::size_t parse_bufsiz(const char* text, std::size_t len);

} // namespace q3d::ports::linux_io
