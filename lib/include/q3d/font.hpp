// q3d/font.hpp - a built-in 5x7 ASCII bitmap font and text drawing on any target.
//
// Glyphs for 0x20..0x7E, drawn for q3d (lib/src/raster/font5x7.cpp): 7 rows of 5 columns, row 0 at
// the top, bit 4 of a row the leftmost column. A character cell is 6 x 8 pixels (one column and one row
// of spacing) times `scale`. Characters outside 0x20..0x7E draw as '?'; '\n' starts a new line at x.
//   draw_text(t, x, y, text, c, scale)  (x, y) = top-left of the first cell; clipped to t.bounds()
//   text_width(text, scale)             width of the widest line, without the trailing spacing column
//   text_height(text, scale)            lines * 8 * scale, without the last spacing row
// scale outside 1..max_text_scale draws nothing and measures 0. A null text is the empty string.
#pragma once
#include <cstdint>

#include "q3d/draw2d.hpp"
#include "q3d/target.hpp"

namespace q3d {

inline constexpr int font_glyph_w = 5, font_glyph_h = 7;
inline constexpr int font_cell_w = 6, font_cell_h = 8;
inline constexpr char font_first = 0x20, font_last = 0x7E;
inline constexpr int max_text_scale = 4096;

// Row bits of `ch` (7 entries); '?' for characters without a glyph.
[[nodiscard]] const std::uint8_t* font_glyph(char ch);

[[nodiscard]] int text_width(const char* text, int scale = 1);
[[nodiscard]] int text_height(const char* text, int scale = 1);

template <class T>
void draw_glyph(T& t, int x, int y, char ch, typename T::pixel_type c, int scale = 1) {
    if (scale < 1 || scale > max_text_scale) return;
    const std::uint8_t* rows = font_glyph(ch);
    for (int r = 0; r < font_glyph_h; ++r) {
        const unsigned bits = rows[r];
        int col = 0;
        while (col < font_glyph_w) {  // one fill per run of set bits
            if (!(bits & (0x10u >> col))) { ++col; continue; }
            int end = col;
            while (end < font_glyph_w && (bits & (0x10u >> end))) ++end;
            const std::int64_t px0 = x + std::int64_t(col) * scale, py0 = y + std::int64_t(r) * scale;
            fill_rect(t, detail::clamped_rect(px0, py0, px0 + std::int64_t(end - col) * scale, py0 + scale), c);
            col = end;
        }
    }
}

template <class T>
void draw_text(T& t, int x, int y, const char* text, typename T::pixel_type c, int scale = 1) {
    if (text == nullptr || scale < 1 || scale > max_text_scale) return;
    std::int64_t cx = x, cy = y;
    for (const char* p = text; *p != '\0'; ++p) {
        if (*p == '\n') {
            cx = x;
            cy += std::int64_t(font_cell_h) * scale;
            continue;
        }
        if (cx >= INT32_MIN && cx <= INT32_MAX && cy >= INT32_MIN && cy <= INT32_MAX)  // else wholly outside
            draw_glyph(t, static_cast<int>(cx), static_cast<int>(cy), *p, c, scale);
        cx += std::int64_t(font_cell_w) * scale;
    }
}

} // namespace q3d
