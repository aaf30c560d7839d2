// q3d/raster/solid_shader.hpp - the simplest span shader: one colour, optional depth test.
//
// solid_shader<Target> fills each span with a colour. solid_shader<Target, depth_buffer> also tests
// and writes depth per pixel (passes when z < stored, strictly; stores z >> 16) and writes each run of
// passing pixels with one fill_span. The depth choice is a template parameter: no configuration
// branch runs per pixel, and no_depth pays nothing. The depth buffer must cover every pixel the target
// does (same width, same band rows). Per pixel: 32-bit add, shift, compare.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/depth.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/target.hpp"

namespace q3d {

template <class Target, class Depth = no_depth>
class solid_shader {
    static_assert(is_target_v<Target>, "solid_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    static constexpr bool uses_depth = !std::is_same_v<Depth, no_depth>;

    constexpr solid_shader(Target& target, pixel_type color) : target_(&target), color_(color) {
        static_assert(sizeof(Depth) > 0 && !std::is_same_v<Depth, depth_buffer>, "pass the depth buffer");
    }
    constexpr solid_shader(Target& target, Depth& depth, pixel_type color)
        : target_(&target), depth_(&depth), color_(color) {}

    constexpr void set_color(pixel_type c) { color_ = c; }

    template <int NV>
    constexpr void operator()(const span<NV>& s) const {
        if constexpr (std::is_same_v<Depth, no_depth>) {
            target_->fill_span(s.x0, s.y, s.x1 - s.x0, color_);
        } else {
            std::uint16_t* zrow = depth_->row(s.y);
            std::uint32_t z = s.z;
            const std::uint32_t dz = static_cast<std::uint32_t>(s.dz);
            int run = s.x1;  // first pixel of the current passing run, s.x1 when none
            for (int x = s.x0; x < s.x1; ++x, z += dz) {
                const std::uint16_t zz = static_cast<std::uint16_t>(z >> 16);
                if (zz < zrow[x]) {
                    zrow[x] = zz;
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
    Depth* depth_ = nullptr;
    pixel_type color_;
};

} // namespace q3d
