// q3d/shade/writer.hpp - what every span kernel shares: the depth test and batched pixel output.
//
// Depth is a template choice (q3d/depth.hpp): with no_depth the test is `true` at compile time and
// vanishes; with depth_buffer it is solid_shader's rule (pass when z >> 16 < stored, strictly; the
// passing value is stored). Pixels go out through run_writer: into a target with direct rows
// (target.hpp: a framebuffer or band) each pixel is stored once, in place; any other target gets
// consecutive pixels of a row collected in a small stack buffer and each run handed over with one
// write_span (targets only ever see 0 < n and pixels inside the span, so inside their bounds).
// `has_depth<Depth>` is what every kernel declares as `uses_depth` (raster/span.hpp), so the
// rasterizer sets up no depth plane for a kernel drawing without a depth buffer. Per pixel: 32-bit
// ops only.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/depth.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/target.hpp"

namespace q3d::shade {

inline constexpr int run_buffer_pixels = 32;

template <class Depth>
inline constexpr bool has_depth = !std::is_same_v<Depth, no_depth>;

// One row's depth test: z walks along the span in 16.16, row points at the depth buffer's row.
template <class Depth>
class depth_cursor {
public:
    template <int NV>
    constexpr depth_cursor(Depth* d, const span<NV>& s) : z_(s.z), dz_(static_cast<std::uint32_t>(s.dz)) {
        if constexpr (has_depth<Depth>) row_ = d->row(s.y);
        else (void)d;
    }
    // Test-and-set at pixel x, then step to the next pixel. Always inlined: a call per pixel costs
    // more than the test (-Os on the Cortex-M0 otherwise makes it a function).
    [[gnu::always_inline]] constexpr bool pass(int x) {
        if constexpr (has_depth<Depth>) {
            const std::uint16_t zz = static_cast<std::uint16_t>(z_ >> 16);
            z_ += dz_;
            const bool ok = zz < row_[x];
            if (ok) row_[x] = zz;
            return ok;
        } else {
            (void)x;
            return true;
        }
    }

private:
    std::uint32_t z_, dz_;
    std::uint16_t* row_ = nullptr;
};

// Pixels of one row: stored in place where the target has direct rows, else batched into write_span.
template <class Target, bool Direct = has_direct_rows_v<Target>>
class run_writer {
public:
    using pixel_type = typename Target::pixel_type;
    constexpr run_writer(Target& t, int y) : row_(t.direct_row(y)) {}
    run_writer(const run_writer&) = delete;
    run_writer& operator=(const run_writer&) = delete;

    [[gnu::always_inline]] constexpr void put(int x, pixel_type p) { row_[x] = p; }
    constexpr void flush() {}

private:
    pixel_type* row_;
};

template <class Target>
class run_writer<Target, false> {
public:
    using pixel_type = typename Target::pixel_type;
    constexpr run_writer(Target& t, int y) : t_(&t), y_(y) {}
    run_writer(const run_writer&) = delete;
    run_writer& operator=(const run_writer&) = delete;
    ~run_writer() { flush(); }

    constexpr void put(int x, pixel_type p) {
        if (n_ == run_buffer_pixels || (n_ != 0 && x != x0_ + n_)) flush();
        if (n_ == 0) x0_ = x;
        buf_[n_++] = p;
    }
    constexpr void flush() {
        if (n_ != 0) t_->write_span(x0_, y_, n_, buf_);
        n_ = 0;
    }

private:
    Target* t_;
    int y_, x0_ = 0, n_ = 0;
    pixel_type buf_[run_buffer_pixels]{};
};

} // namespace q3d::shade
