// q3d/ports/wire.hpp - pixel formats to the bytes a panel reads.
//
// A 16-bit panel (COLMOD 16 bpp) reads RGB565 high byte first; an 18-bit panel reads three bytes whose
// high 6 bits are R, G, B. `rgb565_be` buffers already hold the 16-bit wire bytes and `rgb666` buffers
// the 18-bit ones: they stream without conversion (`streams_as_is`). Everything else is converted through
// rgb8 (truncating, as pixel.hpp's from_rgb8 does). All per-pixel work is shifts and masks on 32-bit
// values: no multiplies, no divisions.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "q3d/pixel.hpp"

namespace q3d::ports {

// Whether a buffer of F is byte-for-byte the wire format of a panel with `bpp` bytes per pixel.
template <class F>
[[nodiscard]] constexpr bool streams_as_is(int bpp) {
    if constexpr (std::is_same_v<F, rgb565_be>) {
        return bpp == 2 && sizeof(F) == 2;
    } else if constexpr (std::is_same_v<F, rgb666>) {
        return bpp == 3 && sizeof(F) == 3;
    } else {
        return false;
    }
}

namespace detail {
template <class F>
constexpr std::uint16_t wire565(const F& p) {
    if constexpr (std::is_same_v<F, rgb565>) {
        return p.v;
    } else if constexpr (std::is_same_v<F, rgb565_be>) {
        return rgb565_be::swap(p.v);
    } else {
        const rgb8 c = p.to_rgb8();
        return rgb565::from_rgb8(c.r, c.g, c.b).v;
    }
}
} // namespace detail

// Encode up to n pixels into out, which holds `cap` bytes; bpp is 2 or 3 (anything else encodes
// nothing). Returns the pixels encoded: min(n, cap / bpp).
template <class F>
constexpr std::size_t encode_pixels(const F* px, std::size_t n, int bpp, std::uint8_t* out, std::size_t cap) {
    if (bpp == 2) {
        if (n > cap / 2) n = cap / 2;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint16_t v = detail::wire565(px[i]);
            out[2 * i] = static_cast<std::uint8_t>(v >> 8);
            out[2 * i + 1] = static_cast<std::uint8_t>(v & 0xFFu);
        }
        return n;
    }
    if (bpp == 3) {
        if (n > cap / 3) n = cap / 3;
        for (std::size_t i = 0; i < n; ++i) {
            const rgb8 c = px[i].to_rgb8();
            out[3 * i] = static_cast<std::uint8_t>(c.r & 0xFCu);
            out[3 * i + 1] = static_cast<std::uint8_t>(c.g & 0xFCu);
            out[3 * i + 2] = static_cast<std::uint8_t>(c.b & 0xFCu);
        }
        return n;
    }
    return 0;
}

} // namespace q3d::ports
