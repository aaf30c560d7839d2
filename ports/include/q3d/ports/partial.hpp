// q3d/ports/partial.hpp - partial updates: send only what changed since the last frame.
//
// Two strategies, the user picks by RAM (both satisfy the same `send_band(driver, band)` call, so the
// band sink and the frame loop do not change):
//
//   frame_diff<F>     keeps a copy of the last frame the glass shows (caller-owned, width * height
//                     pixels: 115,200 bytes at 240x240 RGB565). Exact: per row it finds the first and
//                     last changed pixel and sends that span; spans of consecutive rows merge into one
//                     window while merging costs fewer bytes than a new window (`window_cost` bytes, 11
//                     on the wire plus whatever per-command overhead the transport has).
//   row_hash_diff<F>  keeps a 32-bit hash per group of `rows_per_hash` rows (caller-owned, 4 bytes per
//                     group: 960 bytes at 240 rows, 1 row per group). Sends whole changed groups, full
//                     width. Not exact: a changed group whose FNV-1a hash collides with the old one (odds
//                     2^-32 per changed group) stays stale until it changes again; invalidate() now and
//                     then if that matters. Bands must start on a group boundary (band_lines a multiple
//                     of rows_per_hash), else bad_argument.
//
// Both start invalid (the first frame, or after invalidate(), sends everything). Bytes per frame: read
// the driver's stats() before and after a frame. Per-pixel work: 32-bit compares (frame_diff) or one
// 32x32->32 multiply per byte (FNV-1a); no divisions.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/driver.hpp"
#include "q3d/target.hpp"

namespace q3d::ports {

template <class F>
class frame_diff {
public:
    // `previous` holds width * height pixels and is owned by the caller; its content does not matter.
    constexpr frame_diff(F* previous, int width, int height, int window_cost = 24)
        : prev_(previous), w_(width), h_(height), window_cost_(window_cost) {}

    constexpr void invalidate() { valid_ = false; }

    template <class Bus>
    [[nodiscard]] status send_band(panel_driver<Bus>& drv, const framebuffer<F>& band) {
        if (prev_ == nullptr || band.validate() != status::ok || band.width() != w_ || drv.width() != w_ ||
            band.bounds().y0 < 0 || band.bounds().y1 > h_)
            return status::bad_argument;
        const rect b = band.bounds();
        if (b.y0 == 0) frame_ok_ = true;
        rect cur{};  // the window being grown, empty when none
        for (int y = b.y0; y < b.y1; ++y) {
            int a = 0, e = w_;
            if (valid_) changed_span(band.row(y), prev_row(y), a, e);
            if (a >= e) {  // row unchanged: close the open window
                if (status s = flush(drv, band, cur); s != status::ok) return s;
                continue;
            }
            if (!cur.empty() && worth_merging(cur, a, e)) {
                cur.x0 = a < cur.x0 ? a : cur.x0;
                cur.x1 = e > cur.x1 ? e : cur.x1;
                cur.y1 = y + 1;
            } else {
                if (status s = flush(drv, band, cur); s != status::ok) return s;
                cur = rect{a, y, e, y + 1};
            }
        }
        if (status s = flush(drv, band, cur); s != status::ok) return s;
        if (b.y1 == h_ && frame_ok_) valid_ = true;  // the next frame diffs against this one
        return status::ok;
    }

private:
    F* prev_row(int y) { return prev_ + static_cast<std::ptrdiff_t>(y) * w_; }

    void changed_span(const F* now, const F* old, int& a, int& e) const {
        a = 0;
        while (a < w_ && now[a] == old[a]) ++a;
        e = w_;
        while (e > a && now[e - 1] == old[e - 1]) --e;
    }

    // Merging row span [a, e) into cur costs the extra pixels of the union; not merging costs a window.
    bool worth_merging(rect cur, int a, int e) const {
        const int ux0 = a < cur.x0 ? a : cur.x0, ux1 = e > cur.x1 ? e : cur.x1;
        const long merged = static_cast<long>(ux1 - ux0) * (cur.height() + 1);
        const long apart = static_cast<long>(cur.width()) * cur.height() + (e - a);
        return (merged - apart) * 2 <= window_cost_;  // in bytes at 2 bytes/pixel (conservative for 3)
    }

    template <class Bus>
    status flush(panel_driver<Bus>& drv, const framebuffer<F>& band, rect& cur) {
        if (cur.empty()) return status::ok;
        const status s = drv.write_rect(cur, band.row(cur.y0) + cur.x0, band.stride());
        if (s == status::ok) {
            for (int y = cur.y0; y < cur.y1; ++y) {
                const F* src = band.row(y);
                F* dst = prev_row(y);
                for (int x = cur.x0; x < cur.x1; ++x) dst[x] = src[x];
            }
        } else {
            valid_ = frame_ok_ = false;  // the glass may hold a partial window: resend everything next time
        }
        cur = rect{};
        return s;
    }

    F* prev_;
    int w_, h_, window_cost_;
    bool valid_ = false, frame_ok_ = false;
};

template <class F>
class row_hash_diff {
public:
    // `hashes` holds (height + rows_per_hash - 1) / rows_per_hash entries, caller-owned.
    constexpr row_hash_diff(std::uint32_t* hashes, int width, int height, int rows_per_hash = 1)
        : hashes_(hashes), w_(width), h_(height), g_(rows_per_hash) {}

    constexpr void invalidate() { valid_ = false; }
    [[nodiscard]] static constexpr int groups_for(int height, int rows_per_hash) {
        return (height + rows_per_hash - 1) / rows_per_hash;
    }

    template <class Bus>
    [[nodiscard]] status send_band(panel_driver<Bus>& drv, const framebuffer<F>& band) {
        const rect b = band.bounds();
        if (hashes_ == nullptr || g_ <= 0 || band.validate() != status::ok || band.width() != w_ ||
            drv.width() != w_ || b.y0 < 0 || b.y1 > h_ || b.y0 % g_ != 0 || (b.height() % g_ != 0 && b.y1 != h_))
            return status::bad_argument;
        if (b.y0 == 0) frame_ok_ = true;
        int run_start = -1;  // first row of the run of changed groups being collected
        for (int y = b.y0; y < b.y1; y += g_) {
            const int y_end = (y + g_ < b.y1) ? y + g_ : b.y1;
            const std::uint32_t h = hash_rows(band, y, y_end);
            std::uint32_t& slot = hashes_[y / g_];
            const bool changed = !valid_ || slot != h;
            slot = h;
            if (changed && run_start < 0) run_start = y;
            if (!changed && run_start >= 0) {
                if (status s = send_rows(drv, band, run_start, y); s != status::ok) return s;
                run_start = -1;
            }
        }
        if (run_start >= 0)
            if (status s = send_rows(drv, band, run_start, b.y1); s != status::ok) return s;
        if (b.y1 == h_ && frame_ok_) valid_ = true;
        return status::ok;
    }

private:
    // FNV-1a over the rows' bytes (32-bit multiply, modular: no overflow).
    std::uint32_t hash_rows(const framebuffer<F>& band, int y0, int y1) const {
        std::uint32_t h = 2166136261u;
        for (int y = y0; y < y1; ++y) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(band.row(y));
            const std::size_t n = static_cast<std::size_t>(w_) * sizeof(F);
            for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
        }
        return h;
    }

    template <class Bus>
    status send_rows(panel_driver<Bus>& drv, const framebuffer<F>& band, int y0, int y1) {
        const status s = drv.write_rect(rect{0, y0, w_, y1}, band.row(y0), band.stride());
        if (s != status::ok) valid_ = frame_ok_ = false;
        return s;
    }

    std::uint32_t* hashes_;
    int w_, h_, g_;
    bool valid_ = false, frame_ok_ = false;
};

} // namespace q3d::ports
