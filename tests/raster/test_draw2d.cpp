// 2D overlays: clear, rectangles, h/v lines, clipped Bresenham lines and text, checked as pixels
// (ASCII-art expectations) on the counting mock target, which fails on any out-of-bounds write.
#include <gtest/gtest.h>

#include <climits>
#include <random>
#include <string>

#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "raster_support.hpp"

using namespace raster_test;
using q3d::gray8;
using q3d::rect;
using q3d::status;

namespace {

// The target as art: '.' for never written, else the digit of the last value written.
std::string art(const mock_target<>& m) {
    std::string s;
    for (int y = m.area.y0; y < m.area.y1; ++y) {
        for (int x = m.area.x0; x < m.area.x1; ++x)
            s += m.at(x, y) == 0 ? '.' : static_cast<char>('0' + m.value[m.index(x, y)].v % 10);
        s += '\n';
    }
    return s;
}

TEST(RasterDraw2d, RectanglesAndAxisLinesClip) {
    mock_target<> m(rect{0, 0, 8, 5});
    q3d::fill_rect(m, rect{-3, -3, 2, 2}, gray8{1});
    q3d::fill_rect(m, rect{6, 3, 100, 100}, gray8{2});
    q3d::hline(m, 3, 0, 100, gray8{3});
    q3d::vline(m, 4, -10, 14, gray8{4});
    q3d::hline(m, INT_MAX - 2, 1, INT_MAX, gray8{5});  // no overflow, nothing visible
    q3d::vline(m, 2, INT_MIN, INT_MAX, gray8{6});  // ends at -1: nothing
    q3d::vline(m, 2, -5, 8, gray8{6});
    q3d::fill_rect(m, rect{5, 1, 5, 3}, gray8{7});     // empty
    EXPECT_EQ(art(m),
              "11634333\n"
              "116.4...\n"
              "..6.4...\n"
              "....4.22\n"
              "......22\n");
    EXPECT_EQ(m.bad_writes, 0);
    mock_target<> c(rect{-2, 10, 3, 12});
    q3d::clear(c, gray8{9});
    EXPECT_EQ(art(c), "99999\n99999\n");
}

TEST(RasterDraw2d, LinesAsArt) {
    mock_target<> m(rect{0, 0, 9, 5});
    ASSERT_EQ(q3d::draw_line(m, 0, 0, 8, 4, gray8{1}), status::ok);
    ASSERT_EQ(q3d::draw_line(m, 8, 0, 8, 0, gray8{2}), status::ok);  // a point
    ASSERT_EQ(q3d::draw_line(m, 1, 4, 3, -2, gray8{3}), status::ok);  // steep, leaves the top
    EXPECT_EQ(art(m),
              "1.3.....2\n"
              ".13......\n"
              "..311....\n"
              ".3...11..\n"
              ".3.....11\n");
}

// Independent reference: for each column (x-major) or row (y-major) of the bounds, the pixel of the
// unclipped line there, per the documented formula.
long reference_mismatches(const mock_target<>& m, long x0, long y0, long x1, long y1) {
    const long dx = x1 - x0, dy = y1 - y0;
    const bool xm = std::labs(dx) >= std::labs(dy);
    const long n = xm ? std::labs(dx) : std::labs(dy), dm = xm ? std::labs(dy) : std::labs(dx);
    const long smaj = (xm ? dx : dy) < 0 ? -1 : 1, smin = (xm ? dy : dx) < 0 ? -1 : 1;
    long mismatches = 0, expected = 0;
    const long lo = xm ? m.area.x0 : m.area.y0, hi = xm ? m.area.x1 : m.area.y1;
    for (long c = lo; c < hi; ++c) {
        const long k = (c - (xm ? x0 : y0)) * smaj;
        if (k < 0 || k > n) continue;
        const __int128 num = __int128(2) * k * dm + n;
        const long off = n == 0 ? 0 : static_cast<long>(num / (2 * n));
        const long minor = (xm ? y0 : x0) + smin * off;
        const long px = xm ? c : minor, py = xm ? minor : c;
        if (!m.area.contains(static_cast<int>(px), static_cast<int>(py)) || px != static_cast<int>(px) ||
            py != static_cast<int>(py))
            continue;
        ++expected;
        mismatches += m.at(static_cast<int>(px), static_cast<int>(py)) != 1;
    }
    return mismatches + (m.writes - expected);  // anything drawn beyond the reference counts too
}

TEST(RasterDraw2d, ClippedLinesMatchUnclippedBresenham) {
    std::mt19937 rng(seed("RasterDraw2d.Lines"));
    const rect areas[] = {{0, 0, 40, 30}, {-7, 50, 13, 57}, {3, -20, 4, 20}};
    for (int reach : {45, 500, 100000, q3d::max_line_coord}) {
        std::uniform_int_distribution<int> p(-reach, reach);
        for (const rect& a : areas)
            for (int i = 0; i < 400; ++i) {
                mock_target<> m(a);
                const int x0 = p(rng), y0 = p(rng);
                // Some lines aimed through the area, so that clipping has work to do.
                const int x1 = (i % 3) ? p(rng) : 2 * (a.x0 + 5) - x0, y1 = (i % 3) ? p(rng) : 2 * (a.y0 + 3) - y0;
                ASSERT_EQ(q3d::draw_line(m, x0, y0, x1, y1, gray8{1}), status::ok);
                ASSERT_EQ(m.bad_writes, 0);
                ASSERT_EQ(reference_mismatches(m, x0, y0, x1, y1), 0)
                    << "line " << x0 << "," << y0 << " -> " << x1 << "," << y1;
            }
    }
}

TEST(RasterDraw2d, LinesBeyondTheCoordinateLimitAreRejected) {
    mock_target<> m(rect{0, 0, 10, 10});
    EXPECT_EQ(q3d::draw_line(m, INT_MIN, 0, 5, 5, gray8{1}), status::bad_argument);
    EXPECT_EQ(q3d::draw_line(m, 0, 0, 5, q3d::max_line_coord + 1, gray8{1}), status::bad_argument);
    EXPECT_EQ(q3d::draw_line(m, 0, 0, 5, -q3d::max_line_coord, gray8{1}), status::ok);
    EXPECT_EQ(m.bad_writes, 0);
}

TEST(RasterDraw2d, TextAsArt) {
    mock_target<> m(rect{0, 0, 12, 8});
    q3d::draw_text(m, 0, 0, "Hi", gray8{1});
    EXPECT_EQ(art(m),
              "1...1...1...\n"
              "1...1.......\n"
              "1...1..11...\n"
              "11111...1...\n"
              "1...1...1...\n"
              "1...1...1...\n"
              "1...1..111..\n"
              "............\n");
    EXPECT_EQ(q3d::text_width("Hi"), 11);
    EXPECT_EQ(q3d::text_width("Hi", 3), 33);
    EXPECT_EQ(q3d::text_width(""), 0);
    EXPECT_EQ(q3d::text_width("ab\nlonger\nc"), 35);
    EXPECT_EQ(q3d::text_height("ab\nc", 2), 30);
    EXPECT_EQ(q3d::text_width(nullptr), 0);
}

TEST(RasterDraw2d, TextScaledClippedAndUnknownCharacters) {
    mock_target<> m(rect{0, 0, 6, 4});
    q3d::draw_text(m, -4, -6, "T", gray8{2}, 2);  // the bottom-right of a scaled T
    EXPECT_EQ(art(m),
              "22....\n"
              "22....\n"
              "22....\n"
              "22....\n");
    mock_target<> q(rect{0, 0, 5, 7}), u(rect{0, 0, 5, 7});
    q3d::draw_text(q, 0, 0, "?", gray8{1});
    q3d::draw_text(u, 0, 0, "\x01", gray8{1});
    EXPECT_EQ(art(q), art(u));
    mock_target<> far(rect{0, 0, 4, 4});
    q3d::draw_text(far, INT_MAX - 3, INT_MIN, "far away text", gray8{1}, q3d::max_text_scale);
    q3d::draw_text(far, 0, 0, "x", gray8{1}, 0);
    EXPECT_EQ(far.writes, 0);
    EXPECT_EQ(far.bad_writes, 0);
}

TEST(RasterDraw2d, EveryGlyphFitsItsCell) {
    for (int ch = q3d::font_first; ch <= q3d::font_last; ++ch) {
        const std::uint8_t* g = q3d::font_glyph(static_cast<char>(ch));
        for (int r = 0; r < q3d::font_glyph_h; ++r) EXPECT_LT(g[r], 32) << ch;
        if (ch != ' ') {
            int bits = 0;
            for (int r = 0; r < q3d::font_glyph_h; ++r) bits |= g[r];
            EXPECT_NE(bits, 0) << "glyph " << static_cast<char>(ch) << " is empty";
        }
    }
}

} // namespace
