// The buffer fills: framebuffer::fill_span and depth_buffer::clear store 16-bit entries two to a 32-bit
// word between a leading entry on a 2- but not 4-byte boundary and a trailing odd one
// (target.hpp detail::fill16). Checked exhaustively over starts and lengths 0..40, on 4-byte aligned and
// misaligned buffers, odd and even strides and rows: every entry of the span holds the value, every
// other entry of the buffer is unchanged. The other formats' fill_span (four a turn) is checked too.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <type_traits>

#include "q3d/depth.hpp"
#include "q3d/target.hpp"

namespace {

constexpr int max_len = 40;            // starts and lengths 0..40
constexpr int width = 2 * max_len + 1;  // every start + length fits a row
constexpr int rows = 3;                 // row 1 of an odd stride starts on the other alignment
constexpr int pool = 2 + (width + 1) * rows + 2;

// An entry of format E from 16 bits (gray8 keeps the low 8, rgb888 spreads them).
template <class E>
E entry(unsigned v) {
    if constexpr (std::is_same_v<E, std::uint16_t>) {
        return static_cast<std::uint16_t>(v);
    } else if constexpr (std::is_same_v<E, q3d::rgb888>) {
        return q3d::rgb888{static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 4)};
    } else {
        return E{static_cast<decltype(E::v)>(v)};
    }
}

// The sentinel entry i of the pool holds before a fill: distinct from its neighbours and from the fill
// values below.
template <class E>
E sentinel(int i) {
    return entry<E>(0x5A00u + 37u * static_cast<unsigned>(i));
}

// Fill values: halves that differ (a word built wrong shows), and the all-ones and all-zeros patterns a
// compiler may turn into memset.
constexpr unsigned values[] = {0x1234u, 0xFFFFu, 0x0000u, 0x8001u};

// The pool, 4-byte aligned, reset to the sentinels.
template <class E>
struct entry_pool {
    alignas(4) E e[pool];
    void reset() {
        for (int i = 0; i < pool; ++i) e[i] = sentinel<E>(i);
    }
    // "" when e[i] == (inside(i) ? value : sentinel(i)) for every i, else the first entry that is not.
    template <class Inside>
    std::string check(Inside inside, E value) const {
        for (int i = 0; i < pool; ++i) {
            const E want = inside(i) ? value : sentinel<E>(i);
            if (!(e[i] == want)) return "entry " + std::to_string(i) + (inside(i) ? " (inside)" : " (outside)");
        }
        return "";
    }
};

// fill_span(x, y, n) for every x, n in 0..40 (n = 0 stores nothing) on views that start on an even and an
// odd entry of the aligned pool, with odd and even strides, on each row.
template <class Format>
void check_fill_span() {
    entry_pool<Format> p;
    for (int base = 0; base < 2; ++base)
        for (int stride = width; stride <= width + 1; ++stride)
            for (int y = 0; y < rows; ++y)
                for (unsigned v : values)
                    for (int x = 0; x <= max_len; ++x)
                        for (int n = 0; n <= max_len; ++n) {
                            p.reset();
                            q3d::framebuffer<Format> fb(p.e + base, width, rows, stride);
                            if (n > 0) fb.fill_span(x, y, n, entry<Format>(v));
                            const int first = base + y * stride + x;
                            const std::string bad =
                                p.check([&](int i) { return i >= first && i < first + n; }, entry<Format>(v));
                            ASSERT_EQ(bad, "") << "base " << base << " stride " << stride << " y " << y
                                               << " value " << v << " x " << x << " n " << n;
                        }
}

TEST(RasterFill, FillSpanRgb565EveryStartAndLength) { check_fill_span<q3d::rgb565>(); }
TEST(RasterFill, FillSpanRgb565BeEveryStartAndLength) { check_fill_span<q3d::rgb565_be>(); }
TEST(RasterFill, FillSpanOtherFormatsEveryStartAndLength) {
    check_fill_span<q3d::gray8>();
    check_fill_span<q3d::rgb888>();
}

TEST(RasterFill, OnlySixteenBitFormatsTakeTheWordFill) {
    static_assert(q3d::detail::is_word_fillable_v<q3d::rgb565>);
    static_assert(q3d::detail::is_word_fillable_v<q3d::rgb565_be>);
    static_assert(!q3d::detail::is_word_fillable_v<q3d::gray8>);
    static_assert(!q3d::detail::is_word_fillable_v<q3d::rgb888>);
    static_assert(!q3d::detail::is_word_fillable_v<q3d::rgb666>);
}

// depth_buffer::clear on views starting at every entry 0..40 of the aligned pool, every width 0..40
// (0: an invalid view, nothing stored), 1 to 3 rows, strides of the width and one more.
TEST(RasterFill, DepthClearEveryStartAndWidth) {
    entry_pool<std::uint16_t> p;
    for (int start = 0; start <= max_len; ++start)
        for (int w = 0; w <= max_len; ++w)
            for (int extra = 0; extra < 2; ++extra)
                for (int h = 1; h <= rows; ++h)
                    for (unsigned v : values) {
                        p.reset();
                        const int stride = w + extra;
                        q3d::depth_buffer z(p.e + start, w, h, stride, 5);  // y0 5: rows 5..5+h
                        z.clear(static_cast<std::uint16_t>(v));
                        const auto inside = [&](int i) {
                            const int k = i - start;
                            return w > 0 && k >= 0 && k < h * stride && k % stride < w;
                        };
                        const std::string bad = p.check(inside, static_cast<std::uint16_t>(v));
                        ASSERT_EQ(bad, "") << "start " << start << " width " << w << " stride " << stride
                                           << " rows " << h << " value " << v;
                    }
}

TEST(RasterFill, DepthClearDefaultIsFar) {
    entry_pool<std::uint16_t> p;
    p.reset();
    q3d::depth_buffer z(p.e + 1, 7, 2, 9);
    z.clear();
    EXPECT_EQ(z.at(0, 0), 0xFFFF);
    EXPECT_EQ(z.at(6, 1), 0xFFFF);
    EXPECT_EQ(p.e[1 + 7], sentinel<std::uint16_t>(1 + 7));  // the stride's padding is left alone
}

} // namespace
