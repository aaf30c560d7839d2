// ports/linux/src/transfer_plan.cpp - see transfer_plan.hpp.
#include "q3d/ports/linux/transfer_plan.hpp"

namespace q3d::ports::linux_io {

std::size_t transfer_chunk(const transfer_limits& lim) {
    std::size_t chunk = lim.bufsiz == 0 ? default_bufsiz : lim.bufsiz;
    if (chunk >= dma_align) chunk -= chunk % dma_align;
    if (lim.max_transfer != 0 && lim.max_transfer < chunk) chunk = lim.max_transfer;
    return chunk == 0 ? 1 : chunk;
}

message_plan plan_message(std::size_t remaining, const transfer_limits& lim) {
    const std::size_t chunk = transfer_chunk(lim);
    const std::size_t buf = lim.bufsiz == 0 ? default_bufsiz : lim.bufsiz;
    std::size_t max_xfers = lim.max_transfers;
    if (max_xfers == 0 || max_xfers > max_transfers_per_message) max_xfers = max_transfers_per_message;
    // Whole chunks the bounce buffer takes, each rounded up to the DMA alignment as the kernel does.
    const std::size_t aligned = (chunk + dma_align - 1) / dma_align * dma_align;
    std::size_t fit = buf / aligned;
    if (fit == 0) fit = 1;
    if (fit > max_xfers) fit = max_xfers;
    message_plan p;
    const std::size_t whole = remaining / chunk;
    if (whole >= fit) {
        p.transfers = fit;
        p.bytes = fit * chunk;
    } else {
        const std::size_t tail = remaining - whole * chunk;
        p.transfers = whole + (tail != 0 ? 1 : 0);
        p.bytes = remaining;
    }
    return p;
}

std::size_t count_messages(std::size_t n, const transfer_limits& lim) {
    std::size_t count = 0;
    while (n > 0) {
        n -= plan_message(n, lim).bytes;
        ++count;
    }
    return count;
}

std::size_t parse_bufsiz(const char* text, std::size_t len) {
    std::size_t v = 0, digits = 0;
    for (std::size_t i = 0; i < len && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
        v = v * 10 + static_cast<std::size_t>(text[i] - '0');
        if (v > (std::size_t(1) << 30)) return default_bufsiz;  // absurd: ignore
    }
    return (digits == 0 || v == 0) ? default_bufsiz : v;
}

} // namespace q3d::ports::linux_io
