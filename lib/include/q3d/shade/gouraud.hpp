// q3d/shade/gouraud.hpp - Gouraud and flat span shaders: colour interpolated or constant per triangle.
//
// gouraud_shader reads the three 8.7 intensities of gouraud_vertex (vertex.hpp) from the span (the
// rasterizer carries them with 16 more fraction bits: 8.23) and rounds each pixel's channels to
// nearest. There is no lighting code here at all: a TU that uses only this header's shaders links no
// normalisation and no pow (tests/shade checks the symbols; see docs/shading.md).
// flat_shader fills spans with the colour set per triangle by flat_triangle (flat.hpp); with depth,
// the passing pixels (stored in place on a target with direct rows, else as fill_span runs).
// Per pixel: 3 adds, 3 shifts, a pack, optionally the depth test. 32-bit only. No clamp: a varying at a
// covered pixel lies between the vertex values (0..32640, 8.7) up to 0.32 units (raster/plane.hpp and
// plane32.hpp's bounds over the whole coordinate range), so with the half LSB (64 units) added every
// channel is in [63.68, 32704.32] units: 0..255 after the shift (tests/raster/test_planes.cpp:
// VertexRangeHoldsAtEveryPixel; the fast planes' bound gives 0.313 units at the very edge of the
// coordinate range, the exact 64-bit path 0.25). The precondition: v[0..2] at the vertices within
// [0, 32640], as gouraud_vertex and the adaptive level (a) give them. Varyings outside it (the
// rasterizer accepts +-32767) make channels past 255: wrong colours, masked by the library's pixel
// formats (their from_rgb8 takes the low bits), never memory-unsafe there.
#pragma once
#include <cstdint>

#include "q3d/shade/writer.hpp"

namespace q3d::shade {

template <class Target, class Depth = no_depth>
class gouraud_shader {
    static_assert(is_target_v<Target>, "gouraud_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    static constexpr bool uses_depth = has_depth<Depth>;
    explicit constexpr gouraud_shader(Target& t, Depth* d = nullptr) : target_(&t), depth_(d) {}

    template <int NV>
    void operator()(const span<NV>& s) const {
        static_assert(NV >= 3, "gouraud reads 3 varyings");
        depth_cursor<Depth> z(depth_, s);
        run_writer<Target> out(*target_, s.y);
        // 8.7 << 16 = 8.23; + half an LSB so the shift rounds to nearest.
        std::uint32_t r = static_cast<std::uint32_t>(s.v[0]) + (1u << 22);
        std::uint32_t g = static_cast<std::uint32_t>(s.v[1]) + (1u << 22);
        std::uint32_t b = static_cast<std::uint32_t>(s.v[2]) + (1u << 22);
        const std::uint32_t dr = static_cast<std::uint32_t>(s.dv[0]), dg = static_cast<std::uint32_t>(s.dv[1]),
                            db = static_cast<std::uint32_t>(s.dv[2]);
        for (int x = s.x0; x < s.x1; ++x, r += dr, g += dg, b += db) {
            if (!z.pass(x)) continue;
            out.put(x, pixel_type::from_rgb8(channel(r), channel(g), channel(b)));
        }
    }

private:
    // 8.23 to 0..255 (in range by the bound above: no clamp).
    static constexpr unsigned channel(std::uint32_t v) { return v >> 23; }
    Target* target_;
    Depth* depth_;
};

template <class Target, class Depth = no_depth>
class flat_shader {
    static_assert(is_target_v<Target>, "flat_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    static constexpr bool uses_depth = has_depth<Depth>;
    // Computes the colour of triangle (i0, i1, i2); ctx is what defer_color was given.
    using color_fn = pixel_type (*)(const void* ctx, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2);

    explicit constexpr flat_shader(Target& t, Depth* d = nullptr) : target_(&t), depth_(d) {}
    constexpr void set_color(pixel_type c) {
        color_ = c;
        pending_ = false;
    }
    // The colour of the next spans comes from fn(ctx, i0, i1, i2), evaluated at the first span that
    // reaches the shader: a triangle that is culled or covers no pixel centre never pays for it.
    constexpr void defer_color(color_fn fn, const void* ctx, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
        fn_ = fn;
        ctx_ = ctx;
        tri_[0] = i0;
        tri_[1] = i1;
        tri_[2] = i2;
        pending_ = true;
    }

    template <int NV>
    void operator()(const span<NV>& s) const {
        if (pending_) {
            color_ = fn_(ctx_, tri_[0], tri_[1], tri_[2]);
            pending_ = false;
        }
        if constexpr (!has_depth<Depth>) {
            target_->fill_span(s.x0, s.y, s.x1 - s.x0, color_);
        } else if constexpr (has_direct_rows_v<Target>) {
            fill_direct(s);
        } else {
            fill_passing(s);
        }
    }

private:
    // The depth-tested fill on a target with direct rows: pointers, not indices, the colour and depth
    // step in locals, and a function of its own, so the loop has the Cortex-M0's eight low registers
    // to itself (inlined into the rasterizer's row loop it kept x, z and dz on the stack).
    template <int NV>
    [[gnu::noinline]] void fill_direct(const span<NV>& s) const {
        std::uint16_t* zp = depth_->row(s.y) + s.x0;
        pixel_type* p = target_->direct_row(s.y) + s.x0;
        pixel_type* const end = p + (s.x1 - s.x0);
        const pixel_type c = color_;
        std::uint32_t z = static_cast<std::uint32_t>(s.z);
        const std::uint32_t dz = static_cast<std::uint32_t>(s.dz);
        for (; p < end; ++p, ++zp, z += dz) {
            const std::uint16_t zz = static_cast<std::uint16_t>(z >> 16);
            if (zz < *zp) {
                *zp = zz;
                *p = c;
            }
        }
    }

    // The passing pixels as fill_span runs (targets without direct rows).
    template <int NV>
    void fill_passing(const span<NV>& s) const {
        depth_cursor<Depth> z(depth_, s);
        int run = s.x1;  // start of the current passing run; s.x1: none
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) {
                if (run == s.x1) run = x;
            } else if (run != s.x1) {
                target_->fill_span(run, s.y, x - run, color_);
                run = s.x1;
            }
        }
        if (run != s.x1) target_->fill_span(run, s.y, s.x1 - run, color_);
    }

    Target* target_;
    Depth* depth_;
    mutable pixel_type color_{};
    mutable bool pending_ = false;
    color_fn fn_ = nullptr;
    const void* ctx_ = nullptr;
    std::uint32_t tri_[3] = {0, 0, 0};
};

} // namespace q3d::shade
