// q3d/target.hpp - the target contract every sink satisfies, and the framebuffer that satisfies it.
//
// A target T is anything with
//     using pixel_type = <a format from pixel.hpp>;
//     rect bounds() const;                                   // the frame pixels it holds, half-open
//     void write_span(int x, int y, int n, const pixel_type* px);
//     void fill_span(int x, int y, int n, pixel_type c);
// The renderer only calls write_span/fill_span with 0 < n and [x, x + n) x {y} inside bounds(): targets
// may rely on that and need no checks of their own. A framebuffer, a band buffer, the host simulator's
// sinks and a panel all satisfy it; `static_assert(q3d::is_target_v<T>)` checks a new one.
// Optional, for targets in memory: `pixel_type* direct_row(int y)` returning p with p[x] the pixel
// (x, y) for every x inside bounds(). The span kernels then store each pixel once, in place, instead
// of collecting a run and handing it to write_span (has_direct_rows_v; framebuffer provides it).
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/pixel.hpp"
#include "q3d/status.hpp"

namespace q3d {

// A half-open pixel rectangle [x0, x1) x [y0, y1) in frame coordinates (y down, (0,0) top-left).
struct rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    [[nodiscard]] constexpr int width() const { return x1 - x0; }
    [[nodiscard]] constexpr int height() const { return y1 - y0; }
    [[nodiscard]] constexpr bool empty() const { return x1 <= x0 || y1 <= y0; }
    [[nodiscard]] constexpr bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
    friend constexpr bool operator==(rect a, rect b) { return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1; }
    friend constexpr bool operator!=(rect a, rect b) { return !(a == b); }
};

[[nodiscard]] constexpr rect intersect(rect a, rect b) {
    rect r{a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1};
    if (r.empty()) r = rect{};
    return r;
}

template <class T, class = void>
struct is_target : std::false_type {};

template <class T>
struct is_target<T, std::void_t<typename T::pixel_type,
                                decltype(rect(std::declval<const T&>().bounds())),
                                decltype(std::declval<T&>().write_span(0, 0, 1, std::declval<const typename T::pixel_type*>())),
                                decltype(std::declval<T&>().fill_span(0, 0, 1, std::declval<typename T::pixel_type>()))>>
    : std::true_type {};

template <class T>
inline constexpr bool is_target_v = is_target<T>::value;

template <class T, class = void>
struct has_direct_rows : std::false_type {};

template <class T>
struct has_direct_rows<T, std::void_t<decltype(std::declval<T&>().direct_row(0))>>
    : std::is_same<decltype(std::declval<T&>().direct_row(0)), typename T::pixel_type*> {};

template <class T>
inline constexpr bool has_direct_rows_v = has_direct_rows<T>::value;

namespace detail {

#if defined(__GNUC__)
// A 32-bit word that may alias any object (GCC and Clang), so fill16 can store two 16-bit entries as one
// without breaking strict aliasing.
using alias_word = std::uint32_t __attribute__((__may_alias__));

// Stores w to the `count` 4-byte aligned words from `at`, eight a turn.
inline void fill_words(void* at, unsigned count, std::uint32_t w) {
    auto* p = static_cast<alias_word*>(at);
    alias_word* const stop8 = p + (count & ~7u);
    alias_word* const stop = p + count;
    // Hides w's value from the optimiser: when it knows w is one byte repeated (0xFFFF depth, black) GCC
    // turns these loops into a memset call, which leaves the cost to the C library (newlib-nano's is no
    // faster on the M0: ~0.9 instructions an entry, and the call).
    __asm__("" : "+r"(w));
    for (; p != stop8; p += 8) {
        p[0] = w;
        p[1] = w;
        p[2] = w;
        p[3] = w;
        p[4] = w;
        p[5] = w;
        p[6] = w;
        p[7] = w;
    }
    for (; p != stop; ++p) *p = w;
}
#endif

// Sets d[0, n) (nothing for n <= 0) to c, whose 16 bits are `bits`: one 16-bit store for a leading entry
// that is 2- but not 4-byte aligned, one for a trailing odd entry, and 32-bit stores of the pair in
// between. On a Cortex-M0 that is ~0.8 instructions an entry, against ~2.3 for 16-bit stores four a turn
// and 6 for one a turn (GCC -Os). The word is bits | bits << 16, the same on either endianness.
template <class T>
void fill16(T* d, int n, T c, std::uint16_t bits) {
    static_assert(sizeof(T) == 2, "fill16 stores 16-bit entries");
    if (n <= 0) return;
#if defined(__GNUC__)
    auto un = static_cast<unsigned>(n);
    if ((reinterpret_cast<std::uintptr_t>(d) & 2u) != 0) {
        *d++ = c;
        --un;
    }
    if ((un & 1u) != 0) d[un - 1] = c;
    fill_words(d, un / 2, bits * 0x10001u);
#else
    static_cast<void>(bits);
    for (int i = 0; i < n; ++i) d[i] = c;
#endif
}

// Pixel formats fill16 takes: 16 bits held as a uint16_t `v` (rgb565, rgb565_be).
template <class F, class = void>
struct is_word_fillable : std::false_type {};

template <class F>
struct is_word_fillable<F, std::enable_if_t<std::is_same_v<decltype(F::v), std::uint16_t>>>
    : std::bool_constant<sizeof(F) == 2> {};

template <class F>
inline constexpr bool is_word_fillable_v = is_word_fillable<F>::value;

} // namespace detail

// A view over caller-owned entries holding rows [y0, y0 + height) of a frame `width` entries wide. A full
// buffer has y0 = 0 and height = frame height; a band buffer moves y0 from band to band. It is the
// geometry that framebuffer (colour) and depth_buffer (depth.hpp) share.
template <class T>
class row_view {
public:
    constexpr row_view() = default;
    // stride is in entries (>= width). No allocation: `data` must hold stride * height entries.
    constexpr row_view(T* data, int width, int height, int stride = 0, int y0 = 0)
        : px_(data), w_(width), h_(height), stride_(stride > 0 ? stride : width), y0_(y0) {}

    // status::bad_argument for a null buffer or sizes that are not positive or inconsistent.
    [[nodiscard]] constexpr status validate() const {
        return (px_ == nullptr || w_ <= 0 || h_ <= 0 || stride_ < w_) ? status::bad_argument : status::ok;
    }

    [[nodiscard]] constexpr rect bounds() const { return {0, y0_, w_, y0_ + h_}; }
    [[nodiscard]] constexpr int width() const { return w_; }
    [[nodiscard]] constexpr int height() const { return h_; }
    [[nodiscard]] constexpr int stride() const { return stride_; }
    constexpr void set_origin_y(int y0) { y0_ = y0; }
    [[nodiscard]] constexpr int origin_y() const { return y0_; }

    [[nodiscard]] constexpr T* row(int y) { return px_ + static_cast<long>(y - y0_) * stride_; }
    [[nodiscard]] constexpr const T* row(int y) const { return px_ + static_cast<long>(y - y0_) * stride_; }
    [[nodiscard]] constexpr T& at(int x, int y) { return row(y)[x]; }
    [[nodiscard]] constexpr T at(int x, int y) const { return row(y)[x]; }
    [[nodiscard]] constexpr T* data() { return px_; }
    [[nodiscard]] constexpr const T* data() const { return px_; }

private:
    T* px_ = nullptr;
    int w_ = 0, h_ = 0, stride_ = 0, y0_ = 0;
};

// The colour buffer: a row_view of pixels that satisfies the target contract.
template <class Format>
class framebuffer : public row_view<Format> {
public:
    using pixel_type = Format;
    using row_view<Format>::row_view;

    [[nodiscard]] constexpr Format* direct_row(int y) { return this->row(y); }
    constexpr void write_span(int x, int y, int n, const Format* src) {
        Format* d = this->row(y) + x;
        for (int i = 0; i < n; ++i) d[i] = src[i];
    }
    // 16-bit formats (rgb565, rgb565_be) a word at a time (detail::fill16): clears and flat spans are
    // whole rows. Others four pixels a turn: the loop's compare and branch cost more than a store on a
    // Cortex-M0.
    void fill_span(int x, int y, int n, Format c) {
        Format* d = this->row(y) + x;
        if constexpr (detail::is_word_fillable_v<Format>) {
            detail::fill16(d, n, c, c.v);
        } else {
            Format* const end = d + n;
            for (; end - d >= 4; d += 4) {
                d[0] = c;
                d[1] = c;
                d[2] = c;
                d[3] = c;
            }
            for (; d != end; ++d) *d = c;
        }
    }
};

static_assert(is_target_v<framebuffer<rgb565>>);
static_assert(is_target_v<framebuffer<rgb888>>);
static_assert(has_direct_rows_v<framebuffer<rgb565>>);

} // namespace q3d
