// q3d/crc32.hpp - CRC-32 of bytes (IEEE 802.3: reflected, polynomial 0xEDB88320, initial value and
// final XOR 0xFFFFFFFF; the CRC of zlib, PNG and Ethernet), to compare frames across platforms: a
// firmware's frame against the host's (examples/firmware, bench/m0, examples/hello.cpp).
//
// Nibble-wise: two lookups per byte in a 16-entry table (64 bytes of flash), 32-bit operations only.
// Feeding the bytes in pieces (band by band) gives the value of feeding them at once; value() is final
// after every add(). CRC-32 of "123456789" is 0xCBF43926 (tests/math/test_crc32.cpp).
#pragma once
#include <cstddef>
#include <cstdint>

namespace q3d {

class crc32 {
public:
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        for (std::size_t i = 0; i < bytes; ++i) {
            state_ ^= p[i];
            state_ = table(state_) ^ (state_ >> 4);
            state_ = table(state_) ^ (state_ >> 4);
        }
    }
    [[nodiscard]] std::uint32_t value() const { return ~state_; }

private:
    // The CRC of each low nibble value, shifted through 4 bits of the reflected polynomial.
    static std::uint32_t table(std::uint32_t s) {
        static constexpr std::uint32_t t[16] = {
            0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
            0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu, 0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
        return t[s & 0xFu];
    }
    std::uint32_t state_ = 0xFFFFFFFFu;
};

} // namespace q3d
