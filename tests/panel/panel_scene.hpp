// tests/panel/panel_scene.hpp - what the end-to-end tests draw, and the expected glass image.
//
// The scene is drawn on any target clipped to its bounds (so band by band and full frame give the
// same pixels): a gradient unique at every pixel of a 512x512 area (so any offset, flip or transpose
// shows), lines, text and the test pattern's marker. expected_glass() turns a logical frame into the
// glass's upright view: mirror first, then `rotation` quarter turns clockwise (the ports convention).
#pragma once
#include <cstdint>
#include <vector>

#include "image/image.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/target.hpp"

namespace q3d::test {

template <class T>
q3d::status draw_scene(T& t, int w, int h, int frame = 0) {
    using P = typename T::pixel_type;
    const q3d::rect b = t.bounds();
    std::vector<P> row(static_cast<std::size_t>(w));
    for (int y = b.y0; y < b.y1; ++y) {
        for (int x = 0; x < w; ++x)
            row[std::size_t(x)] = P::from_rgb8(unsigned(x * 8) & 0xF8u, unsigned(y * 4) & 0xFCu,
                                               (unsigned(x >> 5) << 3 | unsigned(y >> 6) << 6 | unsigned(frame * 40)) & 0xF8u);
        t.write_span(0, y, w, row.data());
    }
    q3d::fill_rect(t, q3d::rect{3, 3, 3 + w / 6, 3 + h / 9}, P::from_rgb8(255, 255, 255));
    (void)q3d::draw_line(t, 0, h - 1, w - 1, h / 3, P::from_rgb8(255, 0, 255));
    q3d::draw_text(t, w / 3, h / 2, "q3d", P::from_rgb8(0, 0, 0), 2);
    return q3d::status::ok;
}

template <class F>
q3d::sim::image_rgb to_image(const F* px, int w, int h) {
    q3d::sim::image_rgb img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at(x, y) = px[std::size_t(y) * std::size_t(w) + std::size_t(x)].to_rgb8();
    return img;
}

inline q3d::sim::image_rgb expected_glass(const q3d::sim::image_rgb& logical, int rotation, bool mirror_x) {
    q3d::sim::image_rgb m = logical;
    if (mirror_x)
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x) m.at(x, y) = logical.at(logical.width - 1 - x, y);
    for (int r = 0; r < (rotation & 3); ++r) {  // one quarter turn clockwise
        q3d::sim::image_rgb t(m.height, m.width);
        for (int v = 0; v < t.height; ++v)
            for (int u = 0; u < t.width; ++u) t.at(u, v) = m.at(v, m.height - 1 - u);
        m = t;
    }
    return m;
}

// Index of the first differing pixel, -1 when equal (sizes must match, else 0).
inline long first_difference(const q3d::sim::image_rgb& a, const q3d::sim::image_rgb& b) {
    if (a.width != b.width || a.height != b.height) return 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        if (a.pixels[i] != b.pixels[i]) return static_cast<long>(i);
    return -1;
}

} // namespace q3d::test
