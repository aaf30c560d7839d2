// q3d/shade/combined.hpp - the combined method: exact lighting every 2^k pixels, linear in between.
//
// A span of n pixels [x0, x1) is cut, from x0, into segments of S = 2^k pixels. The lighting is
// evaluated exactly (smooth.hpp: light_varyings) at offsets 0, S, 2S, ... that lie inside the span;
// inside a segment each channel's 8.16 intensity is interpolated linearly, the per-pixel step being
// (I_end - I_start) >> k (a shift, rounded toward zero so no pixel leaves the end points' range).
// The normal at segment end i+1 is the one at end i plus dv << k: an accumulating addition, done in
// modular uint32 exactly like the rasterizer's own v + i * dv, so it never drifts from it.
//
// The last, shorter segment (r = (n - 1) mod S pixels), a template choice:
//   partial_segment::reciprocal (default)  the end value is evaluated exactly at the last pixel and
//       the step is (I_last - I_start) / r, from math's recip32 (1/r to 2^-16 relative; the step is
//       off by < 2^-16 * |I_last - I_start| per pixel): one evaluation at the true end, one recip32
//       per span, no table.
//   partial_segment::extrapolate  the end value is evaluated at offset (m + 1) * S past the span's
//       end, with the normal extrapolated along the span, and the step stays a shift.
// Measured (docs/shading.md): reciprocal is as fast and more accurate near silhouettes.
// k = 0 is exactly phong_shader (every pixel is an end point): tests/shade checks bit equality. At
// k = 0 and on spans of 1-2 pixels the kernel runs a per-pixel loop without segment set-up (exact(),
// also adaptive_shader's exact path): phong_shader's own on the directional fast path, else its own;
// and a last segment of one pixel needs no reciprocal (docs/shading.md, "Combined").
// Per pixel: 3 adds, 3 rounding shifts, a pack, the depth test; per segment one exact evaluation.
#pragma once
#include <cstdint>

#include "q3d/math/recip.hpp"
#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/smooth.hpp"

namespace q3d::shade {

enum class partial_segment : std::uint8_t { reciprocal, extrapolate };

namespace detail {

// (b - a) / r rounded toward zero, with 1/r = m * 2^-shift from recip32 (r >= 1). 32-bit only:
// |b - a| >> 8 <= 65280 and m < 2^16, so the product fits uint32.
[[nodiscard]] inline std::int32_t step_recip(std::uint32_t a, std::uint32_t b, scaled_u16 inv) {
    const bool neg = b < a;
    const std::uint32_t d8 = (neg ? a - b : b - a) >> 8;
    const std::uint32_t mag = (d8 * inv.m) >> (inv.shift - 8);  // shift >= 16 for r >= 1
    return neg ? -static_cast<std::int32_t>(mag) : static_cast<std::int32_t>(mag);
}

// write_ramp's inlining: forced on 64-bit CPUs, where GCC -O3's choice flips with the rest of the
// program (x86-64 callgrind, dirframe/bunny/combined3: 11.30 M a frame inlined, 11.52 M after a change
// elsewhere in adaptive_shader made it a call); left to the compiler on 32-bit ones, where -Os keeps
// it out of line rather than copy it into its four call sites.
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__))
#define Q3D_RAMP_INLINE [[gnu::always_inline]] inline
#else
#define Q3D_RAMP_INLINE inline
#endif

// Writes `len` pixels from x on with intensities starting at i and stepping by st.
template <class Target, class Depth>
Q3D_RAMP_INLINE void write_ramp(run_writer<Target>& out, depth_cursor<Depth>& z, int x, int len, rgb_intensity i,
                       std::int32_t sr, std::int32_t sg, std::int32_t sb) {
    using px = typename Target::pixel_type;
    for (int j = 0; j < len; ++j, ++x) {
        if (z.pass(x)) out.put(x, pack<px>(i));
        i.r = advance(i.r, sr);
        i.g = advance(i.g, sg);
        i.b = advance(i.b, sb);
    }
}
#undef Q3D_RAMP_INLINE

} // namespace detail

template <class Target, class Depth, unsigned Features, int MaxLights = default_max_lights,
          partial_segment Partial = partial_segment::reciprocal>
class combined_shader {
    static_assert(is_target_v<Target>, "combined_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    static constexpr bool uses_depth = has_depth<Depth>;  // no depth plane without a depth buffer
    constexpr combined_shader(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec, int k)
        : target_(&t), depth_(d), light_(lt, spec, 0u), exact_(t, d, lt, spec) {
        set_k(k);
    }
    // k is clamped to 0..max_segment_k.
    constexpr void set_k(int k) { k_ = k < 0 ? 0 : (k > max_segment_k ? max_segment_k : k); }
    // Another lighting for the spans that follow, prepared as the constructor prepares its own (the
    // adaptive kernel's frozen triangles: adaptive_freeze.hpp; a few dozen words copied).
    constexpr void set_lighting(const lighting<MaxLights>& lt, const specular_table& spec) {
        light_ = exact_light<Features, MaxLights>(lt, spec, 0u);
        if constexpr (phong_loop) exact_.set_lighting(lt, spec);
    }
    [[nodiscard]] constexpr int k() const { return k_; }

    template <int NV>
    void operator()(const span<NV>& s) const {
        if constexpr (phong_loop) {
            if (k_ == 0 || s.x1 - s.x0 <= 2) {  // every pixel is a segment end: no segment set-up
                exact_(s);
                return;
            }
        }
        depth_cursor<Depth> z(depth_, s);
        run_writer<Target> out(*target_, s.y);
        const int k = k_, seg = 1 << k_, n = s.x1 - s.x0;
        std::uint32_t v[NV], dv[NV], dseg[NV];
        load_varyings(s, v, dv);
        if (k == 0 || n <= 2) {  // every pixel is a segment end (not phong_loop): no segment set-up
            every_pixel(z, out, s, v, dv);
            return;
        }
        for (int i = 0; i < NV; ++i) dseg[i] = dv[i] << k;  // modular: dv * 2^k
        rgb_intensity a = eval<NV>(v);
        int i = 0;
        for (; i + seg <= n - 1; i += seg) {  // full segments [i, i + seg)
            for (int c = 0; c < NV; ++c) v[c] += dseg[c];
            const rgb_intensity b = eval<NV>(v);
            detail::write_ramp(out, z, s.x0 + i, seg, a, step_shift(a.r, b.r, k), step_shift(a.g, b.g, k),
                               step_shift(a.b, b.b, k));
            a = b;
        }
        const int r = n - 1 - i;  // 0 <= r < seg: pixels i .. n-1 remain
        if (r == 0) {
            detail::write_ramp(out, z, s.x0 + i, 1, a, 0, 0, 0);
        } else if constexpr (Partial == partial_segment::reciprocal) {
            std::uint32_t ve[NV];
            for (int c = 0; c < NV; ++c) ve[c] = v[c] + dv[c] * static_cast<std::uint32_t>(r);
            const rgb_intensity b = eval<NV>(ve);
            if (r == 1) {  // two end points, nothing in between: no reciprocal (same pixels as below)
                detail::write_ramp(out, z, s.x0 + i, 1, a, 0, 0, 0);
                detail::write_ramp(out, z, s.x0 + n - 1, 1, b, 0, 0, 0);
                return;
            }
            const scaled_u16 inv = recip32(static_cast<std::uint32_t>(r));
            detail::write_ramp(out, z, s.x0 + i, r, a, detail::step_recip(a.r, b.r, inv),
                               detail::step_recip(a.g, b.g, inv), detail::step_recip(a.b, b.b, inv));
            detail::write_ramp(out, z, s.x0 + n - 1, 1, b, 0, 0, 0);
        } else {
            for (int c = 0; c < NV; ++c) v[c] += dseg[c];
            const rgb_intensity b = eval<NV>(v);
            detail::write_ramp(out, z, s.x0 + i, r + 1, a, step_shift(a.r, b.r, k), step_shift(a.g, b.g, k),
                               step_shift(a.b, b.b, k));
        }
    }

    // The span with every pixel evaluated (phong_shader's pixels): what operator() does at k = 0 and on
    // spans of 1-2 pixels, and the adaptive kernel's level (c).
    template <int NV>
    void exact(const span<NV>& s) const {
        if constexpr (phong_loop) {
            exact_(s);
        } else {
            depth_cursor<Depth> z(depth_, s);
            run_writer<Target> out(*target_, s.y);
            std::uint32_t v[NV], dv[NV];
            load_varyings(s, v, dv);
            every_pixel(z, out, s, v, dv);
        }
    }

private:
    // Every pixel evaluated, from varyings v stepping by dv (forced inline: operator()'s own loop).
    template <int NV>
    Q3D_SHADE_HOT void every_pixel(depth_cursor<Depth>& z, run_writer<Target>& out, const span<NV>& s, std::uint32_t* v,
                                   const std::uint32_t* dv) const {
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) out.put(x, pack<pixel_type>(eval<NV>(v)));
            for (int c = 0; c < NV; ++c) v[c] += dv[c];
        }
    }
    template <int NV>
    rgb_intensity eval(const std::uint32_t* v) const {
        return light_.template at<NV>(v);
    }
    Target* target_;
    Depth* depth_;
    exact_light<Features, MaxLights> light_;
    // Spans whose every pixel is a segment end, on the directional fast path: phong_shader's loop,
    // whose evaluation is inlined (-Os keeps eval() out of line for its several call sites here: a
    // call per pixel on the Cortex-M0). With point lights or a local viewer this class's own loop
    // measured cheaper (x86-64 callgrind, docs/shading.md, "Combined"). The same pixels either way.
    static constexpr bool phong_loop = !needs_position(Features);
    struct no_phong {
        constexpr no_phong(Target&, Depth*, const lighting<MaxLights>&, const specular_table&) {}
    };
    std::conditional_t<phong_loop, phong_shader<Target, Depth, Features, MaxLights>, no_phong> exact_;
    int k_ = 0;
};

} // namespace q3d::shade
