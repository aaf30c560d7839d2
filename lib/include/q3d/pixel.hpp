// q3d/pixel.hpp - pixel formats as types.
//
// Every format F has: `storage` (what a buffer holds per pixel), `bytes_per_pixel` (on the wire / in
// memory), `static constexpr F from_rgb8(r, g, b)` (8-bit channels; narrower channels keep the high
// bits, i.e. truncate) and `constexpr rgb8 to_rgb8() const` (exact bit replication back to 8 bits, so
// RGB565 expands exactly: 0x1F -> 0xFF). Conversions are pure integer bit operations.
#pragma once
#include <cstdint>

namespace q3d {

struct rgb8 {
    std::uint8_t r, g, b;
    friend constexpr bool operator==(rgb8 p, rgb8 o) { return p.r == o.r && p.g == o.g && p.b == o.b; }
    friend constexpr bool operator!=(rgb8 p, rgb8 o) { return !(p == o); }
};

namespace detail {
constexpr std::uint8_t expand5(unsigned v) { return static_cast<std::uint8_t>((v << 3) | (v >> 2)); }
constexpr std::uint8_t expand6(unsigned v) { return static_cast<std::uint8_t>((v << 2) | (v >> 4)); }
} // namespace detail

// RGB565 in the CPU's native 16-bit order (r in bits 15..11).
struct rgb565 {
    std::uint16_t v;
    static constexpr int bytes_per_pixel = 2;
    static constexpr rgb565 from_rgb8(unsigned r, unsigned g, unsigned b) {
        return {static_cast<std::uint16_t>(((r & 0xF8u) << 8) | ((g & 0xFCu) << 3) | (b >> 3))};
    }
    constexpr rgb8 to_rgb8() const {
        return {detail::expand5(v >> 11u), detail::expand6((v >> 5u) & 0x3Fu), detail::expand5(v & 0x1Fu)};
    }
    friend constexpr bool operator==(rgb565 a, rgb565 b) { return a.v == b.v; }
    friend constexpr bool operator!=(rgb565 a, rgb565 b) { return a.v != b.v; }
};

// RGB565 with its two bytes swapped, so that storing it little-endian puts the big-endian wire order
// (high byte first, as MIPI DCS panels expect) in memory: a band buffer of these streams as is.
struct rgb565_be {
    std::uint16_t v;
    static constexpr int bytes_per_pixel = 2;
    static constexpr std::uint16_t swap(std::uint16_t x) {
        return static_cast<std::uint16_t>((x >> 8) | (x << 8));
    }
    static constexpr rgb565_be from_rgb8(unsigned r, unsigned g, unsigned b) {
        return {swap(rgb565::from_rgb8(r, g, b).v)};
    }
    constexpr rgb8 to_rgb8() const { return rgb565{swap(v)}.to_rgb8(); }
    friend constexpr bool operator==(rgb565_be a, rgb565_be b) { return a.v == b.v; }
    friend constexpr bool operator!=(rgb565_be a, rgb565_be b) { return a.v != b.v; }
};

struct rgb888 {
    std::uint8_t r, g, b;
    static constexpr int bytes_per_pixel = 3;
    static constexpr rgb888 from_rgb8(unsigned r_, unsigned g_, unsigned b_) {
        return {static_cast<std::uint8_t>(r_), static_cast<std::uint8_t>(g_), static_cast<std::uint8_t>(b_)};
    }
    constexpr rgb8 to_rgb8() const { return {r, g, b}; }
    friend constexpr bool operator==(rgb888 p, rgb888 o) { return p.r == o.r && p.g == o.g && p.b == o.b; }
    friend constexpr bool operator!=(rgb888 p, rgb888 o) { return !(p == o); }
};

// 18-bit colour as three bytes, 6 significant bits each in the high bits (what 18-bit panels read).
struct rgb666 {
    std::uint8_t r, g, b;
    static constexpr int bytes_per_pixel = 3;
    static constexpr rgb666 from_rgb8(unsigned r_, unsigned g_, unsigned b_) {
        return {static_cast<std::uint8_t>(r_ & 0xFCu), static_cast<std::uint8_t>(g_ & 0xFCu),
                static_cast<std::uint8_t>(b_ & 0xFCu)};
    }
    constexpr rgb8 to_rgb8() const {
        return {detail::expand6(r >> 2u), detail::expand6(g >> 2u), detail::expand6(b >> 2u)};
    }
    friend constexpr bool operator==(rgb666 p, rgb666 o) { return p.r == o.r && p.g == o.g && p.b == o.b; }
    friend constexpr bool operator!=(rgb666 p, rgb666 o) { return !(p == o); }
};

// Luma with integer BT.601 weights (77, 150, 29)/256, rounded to nearest.
struct gray8 {
    std::uint8_t v;
    static constexpr int bytes_per_pixel = 1;
    static constexpr gray8 from_rgb8(unsigned r, unsigned g, unsigned b) {
        return {static_cast<std::uint8_t>((77u * r + 150u * g + 29u * b + 128u) >> 8)};
    }
    constexpr rgb8 to_rgb8() const { return {v, v, v}; }
    friend constexpr bool operator==(gray8 a, gray8 b) { return a.v == b.v; }
    friend constexpr bool operator!=(gray8 a, gray8 b) { return a.v != b.v; }
};

} // namespace q3d
