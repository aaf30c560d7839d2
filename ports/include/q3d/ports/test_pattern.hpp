// q3d/ports/test_pattern.hpp - a test image that tells a user what is wrong with a panel's settings.
//
// Red, green and blue bars (top to bottom) each labelled with its colour's name on a white tag, a white
// border on the outermost pixels (1 or 2 wide), a white square marker in the top-left corner and the
// word TOP at the top, on black. On the glass:
//   BGR order wrong      the bar labelled RED shows blue and BLUE shows red (green stays)
//   inversion wrong      every colour inverted: the border and tags black, the background white
//   offset wrong         the border is cut on one or two sides (and noise shows on the opposite ones)
//   rotation wrong       the marker and TOP are not at the top-left / top
// Draws on any target (q3d/target.hpp) clipped to its bounds, so it can be drawn into each band of a
// band-by-band frame. `note` (may be null) is printed small at the bottom, e.g. a frame counter.
#pragma once
#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/target.hpp"

namespace q3d::ports {

template <class T>
void draw_test_pattern(T& t, int width, int height, const char* note = nullptr) {
    using P = typename T::pixel_type;
    const P black = P::from_rgb8(0, 0, 0), white = P::from_rgb8(255, 255, 255);
    const P bar_colour[3] = {P::from_rgb8(255, 0, 0), P::from_rgb8(0, 255, 0), P::from_rgb8(0, 0, 255)};
    const char* const bar_label[3] = {"RED", "GREEN", "BLUE"};
    const int small = width < height ? width : height;
    const int border = small >= 160 ? 2 : 1;
    const int scale = small >= 200 ? 2 : 1;
    const int margin = border + 3;

    clear(t, black);
    fill_rect(t, rect{0, 0, width, border}, white);
    fill_rect(t, rect{0, height - border, width, height}, white);
    fill_rect(t, rect{0, 0, border, height}, white);
    fill_rect(t, rect{width - border, 0, width, height}, white);

    const int marker = small / 8;
    fill_rect(t, rect{margin, margin, margin + marker, margin + marker}, white);
    const int top_w = text_width("TOP", scale * 2);
    draw_text(t, (width - top_w) / 2, margin, "TOP", white, scale * 2);

    const int bars_y0 = margin + marker + margin;
    const int note_h = note != nullptr ? text_height("0", scale) + 2 : 0;
    const int bars_y1 = height - margin - note_h;
    const int bar_h = (bars_y1 - bars_y0) / 3;
    for (int i = 0; i < 3; ++i) {
        const int y0 = bars_y0 + i * bar_h;
        fill_rect(t, rect{margin, y0, width - margin, y0 + bar_h - 1}, bar_colour[i]);
        const int tw = text_width(bar_label[i], scale), th = text_height(bar_label[i], scale);
        const int tag_y = y0 + (bar_h - 1 - th) / 2 - 1;
        fill_rect(t, rect{margin + 2, tag_y, margin + 2 + tw + 2, tag_y + th + 2}, white);
        draw_text(t, margin + 3, tag_y + 1, bar_label[i], black, scale);
    }
    if (note != nullptr) draw_text(t, margin, height - margin - note_h + 1, note, white, scale);
}

} // namespace q3d::ports
