// examples/firmware/spi_model.cpp - the SPI side of the two model boards (qemu, host): a glass that
// keeps the CRC-32 of the pixel bytes (those after a RAMWR command) and a DMA that reads its bytes
// when the transfer completes, as a real one reads them while the band is on the wire. See board.hpp.
#include <cstddef>
#include <cstdint>

#include "board.hpp"
#include "q3d/crc32.hpp"

namespace {
bool dc_data = false, selected = false, in_pixels = false, dma_busy = false;
const std::uint8_t* dma_bytes = nullptr;
std::size_t dma_count = 0;
q3d::crc32 crc;

void glass(const std::uint8_t* p, std::size_t n) {
    if (!selected) return;  // the panel ignores the wire while CS is high
    if (!dc_data) {
        in_pixels = n > 0 && p[n - 1] == 0x2C;  // a command byte: RAMWR starts pixel data
        return;
    }
    if (in_pixels) crc.add(p, n);
}
} // namespace

namespace board {

void spi_write(const std::uint8_t* bytes, std::size_t n) { glass(bytes, n); }

void spi_start(const std::uint8_t* bytes, std::size_t n) {
    dma_bytes = bytes;
    dma_count = n;
    dma_busy = true;
}

bool spi_wait() {
    if (dma_busy) glass(dma_bytes, dma_count);
    dma_busy = false;
    return true;
}

void set_dc(bool data) { dc_data = data; }
void set_cs(bool sel) { selected = sel; }
void set_reset(bool) {}
void delay_ms(std::uint32_t) {}  // no panel to wait for in the models
std::uint32_t glass_crc() { return crc.value(); }
void glass_crc_reset() { crc = {}; }

} // namespace board
