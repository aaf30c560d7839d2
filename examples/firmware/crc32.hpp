// examples/firmware/crc32.hpp - CRC-32 (IEEE 802.3, reflected, as zlib's crc32), bit by bit: no table,
// so it costs no flash; the example only checks a frame with it.
#pragma once
#include <cstddef>
#include <cstdint>

namespace example {

// Continue a CRC over n bytes: crc32_update(0, ...) starts one; the result is final at every step.
inline std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
    crc = ~crc;
    for (std::size_t i = 0; i < n; ++i) {
        crc ^= p[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

} // namespace example
