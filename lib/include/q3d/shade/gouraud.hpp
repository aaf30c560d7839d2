// q3d/shade/gouraud.hpp - Gouraud and flat span shaders: colour interpolated or constant per triangle.
//
// gouraud_shader reads the three 8.7 intensities of gouraud_vertex (vertex.hpp) from the span (the
// rasterizer carries them with 16 more fraction bits: 8.23) and rounds each pixel's channels to
// nearest. There is no lighting code here at all: a TU that uses only this header's shaders links no
// normalisation and no pow (tests/shade checks the symbols; see docs/shading.md).
// flat_shader fills spans with the colour set per triangle by flat_triangle (flat.hpp).
// Per pixel: 3 adds, 3 shifts, a pack, optionally the depth test. 32-bit only. Intensities cannot wrap:
// a varying at a covered pixel lies between the vertex values (raster/plane.hpp) up to 0.25 units,
// and the conversion clamps to 0..255 anyway.
#pragma once
#include <cstdint>

#include "q3d/math/clamp.hpp"
#include "q3d/shade/writer.hpp"

namespace q3d::shade {

template <class Target, class Depth = no_depth>
class gouraud_shader {
    static_assert(is_target_v<Target>, "gouraud_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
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
    // 8.23 (modular, as a signed value) to 0..255.
    static constexpr unsigned channel(std::uint32_t v) {
        return static_cast<unsigned>(clamp_i32(static_cast<std::int32_t>(v) >> 23, 0, 255));
    }
    Target* target_;
    Depth* depth_;
};

template <class Target, class Depth = no_depth>
class flat_shader {
    static_assert(is_target_v<Target>, "flat_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    explicit constexpr flat_shader(Target& t, Depth* d = nullptr) : target_(&t), depth_(d) {}
    constexpr void set_color(pixel_type c) { color_ = c; }

    template <int NV>
    void operator()(const span<NV>& s) const {
        if constexpr (!has_depth<Depth>) {
            target_->fill_span(s.x0, s.y, s.x1 - s.x0, color_);
        } else {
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
    }

private:
    Target* target_;
    Depth* depth_;
    pixel_type color_{};
};

} // namespace q3d::shade
