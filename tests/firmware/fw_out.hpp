// Text output for the firmware-style programs: stdio on hosted targets, ARM semihosting on bare metal
// (ports/mcu/baremetal/startup.cpp). No printf, so the bare-metal image links no heap-using libc code.
#pragma once
#include <cstdint>

#if defined(Q3D_FW_BAREMETAL)
#include "baremetal.hpp"
#else
#include <cstdio>
inline void q3d_fw_write(const char* s) { std::fputs(s, stdout); }
#endif

// "name 0123456789abcdef\n"
inline void fw_print_hash(const char* name, std::uint64_t h) {
    char hex[20];
    for (int i = 0; i < 16; ++i) hex[i] = "0123456789abcdef"[(h >> (60 - 4 * i)) & 0xFu];
    hex[16] = '\n';
    hex[17] = 0;
    q3d_fw_write(name);
    q3d_fw_write(" ");
    q3d_fw_write(hex);
}

inline std::uint64_t fw_fnv(std::uint64_t h, const void* data, std::uint32_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (std::uint32_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}
inline constexpr std::uint64_t fw_fnv_seed = 14695981039346656037ull;
