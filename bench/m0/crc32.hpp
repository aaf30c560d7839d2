// bench/m0/crc32.hpp - CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) of a frame's bytes,
// fed band by band; the same value on every platform. Nibble-wise: a 64-byte table in flash.
#pragma once
#include <cstdint>

namespace m0bench {

class crc32 {
public:
    void add(const void* data, std::uint32_t bytes) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        for (std::uint32_t i = 0; i < bytes; ++i) {
            state_ ^= p[i];
            state_ = table(state_) ^ (state_ >> 4);
            state_ = table(state_) ^ (state_ >> 4);
        }
    }
    [[nodiscard]] std::uint32_t value() const { return ~state_; }

private:
    static std::uint32_t table(std::uint32_t s) {
        static constexpr std::uint32_t t[16] = {
            0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
            0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu, 0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
        return t[s & 0xFu];
    }
    std::uint32_t state_ = 0xFFFFFFFFu;
};

} // namespace m0bench
