// q3d/draw2d.hpp - 2D overlays on any target: clear, filled rectangles, lines.
//
// Every function works on any T with is_target_v<T> and clips to t.bounds(): nothing is written
// outside it, whatever the arguments. Text is in font.hpp.
//   clear(t, c)                   every pixel of t.bounds()
//   fill_rect(t, r, c)            the half-open rect r (pixels [x0, x1) x [y0, y1))
//   hline(t, x, y, len, c)        pixels [x, x + len) of row y (len <= 0 draws nothing)
//   vline(t, x, y, len, c)        pixels [y, y + len) of column x
//   draw_line(t, x0, y0, x1, y1, c)  Bresenham from (x0, y0) to (x1, y1), both ends included
// Lines: along the major axis (|dx| >= |dy| makes x major) pixel k = 0..n has minor offset
// floor((2*k*|dminor| + n) / (2*n)), n = |dmajor|, i.e. k*dminor/n rounded to nearest, ties away from
// the start point. Clipping is exact: the pixels drawn are exactly those of the unclipped line that lie
// inside bounds(); the first visible pixel is found with 64-bit arithmetic (per line), then the line
// steps with 32-bit adds. Coordinates must satisfy |v| <= max_line_coord (else bad_argument, no write).
#pragma once
#include <cstdint>

#include "q3d/raster/int_math.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

inline constexpr int max_line_coord = 1 << 28;

template <class T>
void fill_rect(T& t, rect r, typename T::pixel_type c) {
    static_assert(is_target_v<T>, "draw2d needs a target (target.hpp)");
    const rect v = intersect(r, rect(t.bounds()));
    if (v.empty()) return;
    for (int y = v.y0; y < v.y1; ++y) t.fill_span(v.x0, y, v.x1 - v.x0, c);
}

template <class T>
void clear(T& t, typename T::pixel_type c) {
    fill_rect(t, rect(t.bounds()), c);
}

namespace detail {
// A rect from 64-bit corners, clamped to the int range (the caller then clips it to bounds()).
[[nodiscard]] constexpr rect clamped_rect(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) {
    auto c = [](std::int64_t v) {
        return static_cast<int>(v < -0x7FFFFFFFLL ? -0x7FFFFFFFLL : (v > 0x7FFFFFFFLL ? 0x7FFFFFFFLL : v));
    };
    return rect{c(x0), c(y0), c(x1), c(y1)};
}
} // namespace detail

template <class T>
void hline(T& t, int x, int y, int len, typename T::pixel_type c) {
    if (len > 0) fill_rect(t, detail::clamped_rect(x, y, std::int64_t(x) + len, std::int64_t(y) + 1), c);
}

template <class T>
void vline(T& t, int x, int y, int len, typename T::pixel_type c) {
    if (len > 0) fill_rect(t, detail::clamped_rect(x, y, std::int64_t(x) + 1, std::int64_t(y) + len), c);
}

namespace detail {

// k range [k_lo, k_hi] of the pixels whose coordinate base + sign*f(k) lies in [lo, hi), where f is
// the major axis (f(k) = k) or handled by the caller for the minor axis.
struct k_range {
    std::int64_t lo, hi;
};

[[nodiscard]] constexpr k_range major_range(std::int64_t base, int sign, std::int64_t lo, std::int64_t hi) {
    // base + sign*k in [lo, hi - 1]
    return sign > 0 ? k_range{lo - base, hi - 1 - base} : k_range{base - (hi - 1), base - lo};
}

// Minor offsets m(k) = floor((2k*dm + n) / (2n)) within [mlo, mhi]: k range (dm > 0, n >= dm).
[[nodiscard]] constexpr k_range minor_range(std::int64_t n, std::int64_t dm, std::int64_t mlo, std::int64_t mhi) {
    // m(k) >= mlo  <=>  2k*dm >= 2n*mlo - n;   m(k) <= mhi  <=>  2k*dm <= 2n*(mhi + 1) - n - 1
    return {ceil_div(2 * n * mlo - n, 2 * dm), floor_div(2 * n * (mhi + 1) - n - 1, 2 * dm)};
}

// Draws pixels k in [k0, k1] of a line; `plot_run(major, minor, count)` draws `count` pixels along the
// major axis starting at (major, minor). 32-bit stepping: rem < 2n <= 2^30.
template <class PlotRun>
void step_line(std::int32_t major0, int smaj, std::int32_t minor0, int smin, std::int64_t n, std::int64_t dm,
               std::int64_t k0, std::int64_t k1, PlotRun&& plot_run) {
    const std::int64_t num = 2 * k0 * dm + n;
    const std::int64_t two_n = 2 * (n > 0 ? n : 1);
    std::int32_t m = static_cast<std::int32_t>(floor_div(num, two_n));
    std::int32_t rem = static_cast<std::int32_t>(num - std::int64_t(m) * two_n);
    const std::int32_t step = static_cast<std::int32_t>(2 * dm), wrap = static_cast<std::int32_t>(two_n);
    std::int32_t run_start = static_cast<std::int32_t>(k0), run_m = m;
    for (std::int32_t k = static_cast<std::int32_t>(k0); k <= k1; ++k) {
        if (m != run_m) {
            plot_run(major0 + smaj * run_start, minor0 + smin * run_m, k - run_start);
            run_start = k;
            run_m = m;
        }
        rem += step;
        if (rem >= wrap) {
            rem -= wrap;
            ++m;
        }
    }
    plot_run(major0 + smaj * run_start, minor0 + smin * run_m, static_cast<std::int32_t>(k1) + 1 - run_start);
}

} // namespace detail

template <class T>
[[nodiscard]] status draw_line(T& t, int x0, int y0, int x1, int y1, typename T::pixel_type c) {
    static_assert(is_target_v<T>, "draw2d needs a target (target.hpp)");
    auto out = [](int v) { return v < -max_line_coord || v > max_line_coord; };
    if (out(x0) || out(y0) || out(x1) || out(y1)) return status::bad_argument;
    const rect b = t.bounds();
    if (b.empty()) return status::ok;
    const std::int64_t dx = std::int64_t(x1) - x0, dy = std::int64_t(y1) - y0;
    const bool x_major = detail::abs64(dx) >= detail::abs64(dy);
    const std::int64_t n = detail::abs64(x_major ? dx : dy), dm = detail::abs64(x_major ? dy : dx);
    const int smaj = (x_major ? dx : dy) < 0 ? -1 : 1, smin = (x_major ? dy : dx) < 0 ? -1 : 1;
    const int maj0 = x_major ? x0 : y0, min0 = x_major ? y0 : x0;
    const std::int64_t maj_lo = x_major ? b.x0 : b.y0, maj_hi = x_major ? b.x1 : b.y1;
    const std::int64_t min_lo = x_major ? b.y0 : b.x0, min_hi = x_major ? b.y1 : b.x1;

    std::int64_t k0 = 0, k1 = n;
    const detail::k_range kr = detail::major_range(maj0, smaj, maj_lo, maj_hi);
    k0 = detail::max64(k0, kr.lo);
    k1 = detail::min64(k1, kr.hi);
    // Minor offsets allowed: min0 + smin*m in [min_lo, min_hi).
    const std::int64_t mlo = smin > 0 ? min_lo - min0 : min0 - (min_hi - 1);
    const std::int64_t mhi = smin > 0 ? min_hi - 1 - min0 : min0 - min_lo;
    if (dm == 0) {
        if (mlo > 0 || mhi < 0) return status::ok;
    } else {
        const detail::k_range mr = detail::minor_range(n, dm, mlo, mhi);
        k0 = detail::max64(k0, mr.lo);
        k1 = detail::min64(k1, mr.hi);
    }
    if (k0 > k1) return status::ok;
    if (x_major) {
        detail::step_line(maj0, smaj, min0, smin, n, dm, k0, k1, [&](std::int32_t x, std::int32_t y, std::int32_t cnt) {
            t.fill_span(smaj > 0 ? x : x - cnt + 1, y, cnt, c);
        });
    } else {
        detail::step_line(maj0, smaj, min0, smin, n, dm, k0, k1, [&](std::int32_t y, std::int32_t x, std::int32_t cnt) {
            for (std::int32_t i = 0; i < cnt; ++i) t.fill_span(x, y + smaj * i, 1, c);
        });
    }
    return status::ok;
}

} // namespace q3d
