// q3d/shade/adaptive_shader.hpp - the combined kernel with the work chosen per triangle from an error
// budget: three levels, each within the budget (the bounds: adaptive.hpp, adaptive_triangle.hpp).
//
//   (a) whole triangle: the exact lighting at its three vertices (computed once per vertex and frame
//       by adaptive_vertex, carried as three more varyings) interpolated over it: gouraud_shader's
//       loop, Gouraud's cost. Directional lights and a viewer at infinity only (with point lights or a
//       local viewer the positions take those varyings; the rasterizer carries at most 8).
//   (b) segments along its spans: exact ends, linear inside, of any length up to L_max (one segment
//       for a span of n <= L_max + 1 pixels, else 2^k with k = floor(log2 L_max)).
//   (c) exact per pixel (phong's loop), where segments would not fit the budget or not pay.
// With point lights or a local viewer, (b) and (c) may run frozen: L, V and H taken once per
// triangle where their error fits the budget (adaptive_freeze.hpp), the directional lights' fast
// evaluation per pixel, and the segments bounded with what the freeze leaves of the budget.
// With two or more directional lights (viewer at infinity), (b) and (c) run linear on a triangle that
// every light lights all over: the diffuse sum as one 3x3 product (linear_diffuse.hpp), the segments
// bounded with what its error leaves of the budget.
// The hooks, all in this one type:
//   clip_triangle(v)         the pipeline's triangle hook (before clipping; triangle_hook() wraps it):
//                            records the vertices, so level (a) is used only on fan triangles whose
//                            vertices are the mesh's own (a clipped polygon's new vertices carry
//                            interpolated, not exact, lighting);
//   begin_triangle(a, b, c, area2)
//                            the rasterizer's (area2: the set-up's twice signed area; the 3-argument
//                            form computes it), once per rasterized triangle before its spans: the
//                            level (a) decision (adaptive_whole.hpp's quick tests, ~500 operations on
//                            a Cortex-M0; whole_triangle_error, ~4k, only where they cannot tell;
//                            none below whole_min_pixels, where levels (b) and (c) draw it),
//                            the freeze decision (point lights, a local viewer), the linear
//                            decision (two or more directional lights: lit_everywhere, 9 products a
//                            light), and a reset of the lazily computed segment length;
//   first_varying(), varyings_used()
//                            then: the window of 3 varyings the level reads (span_varyings, with
//                            directional lights only: the vertex lighting or the normal) and, counted
//                            from its first, those that get planes (no planes for the rest);
//   operator()(span)         per span of n pixels: (a) when chosen; else n <= 2 or L_max < 2: (c);
//                            else (b), L_max computed at the triangle's first span of 3+ pixels from
//                            triangle_weights and the span's steps (after a ~30-operation lower bound,
//                            cannot_pay, has not already shown L_max < 2).
// Per triangle: 64-bit and a few divisions; per span: compares; per pixel: gouraud_shader's,
// phong_shader's or combined_shader's work. The budget is LSB of an 8-bit channel with 8 fraction
// bits (256 = 1 LSB), the user's dial.
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/geometry/vertex.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/adaptive_freeze.hpp"
#include "q3d/shade/adaptive_triangle.hpp"
#include "q3d/shade/adaptive_whole.hpp"
#include "q3d/shade/combined.hpp"
#include "q3d/shade/gouraud.hpp"
#include "q3d/shade/linear_diffuse.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::shade {

// Varyings of the adaptive kernel: the normal (v[0..2]) and either the vertex intensity (v[3..5],
// 8.7 as gouraud_vertex's, for level (a)) or, with point lights or a local viewer, the position.
template <unsigned Features>
inline constexpr int adaptive_varyings = 6;

// Vertex hook: smooth_vertex's varyings, plus the exact lighting at the vertex when level (a) exists.
template <unsigned Features, int MaxLights>
struct adaptive_vertex {
    const mesh* m;
    const shade_transform* st;
    const lighting<MaxLights>* lt;
    const specular_table* spec;
    bool small = false;  // rows_are_small(st->xf.mvp), once per draw (false: the checked rows)

    [[nodiscard]] clip_vertex<6> operator()(std::uint32_t i) const {
        clip_vertex<6> cv{};
        cv.pos = position(i);
        varyings(i, cv.v);
        return cv;
    }
    // The two parts, for frame_vertex memory's deferred varyings (geometry/frame_vertex.hpp).
    [[nodiscard]] vec4_16 position(std::uint32_t i) const { return smooth_vertex<Features>{m, st, small}.position(i); }
    void varyings(std::uint32_t i, std::int32_t* v) const {
        smooth_vertex<Features>{m, st}.varyings(i, v);
        if constexpr (!needs_position(Features)) {
            const vec3_n n{q2_14::from_raw(static_cast<std::int16_t>(v[0])), q2_14::from_raw(static_cast<std::int16_t>(v[1])),
                           q2_14::from_raw(static_cast<std::int16_t>(v[2]))};
            const std::int32_t p[3] = {0, 0, 0};
            const rgb_intensity I = light_at<Features>(*lt, *spec, n, p);
            v[3] = static_cast<std::int32_t>((I.r + 256u) >> 9);  // 8.16 -> 8.7, rounded
            v[4] = static_cast<std::int32_t>((I.g + 256u) >> 9);
            v[5] = static_cast<std::int32_t>((I.b + 256u) >> 9);
        }
    }
};

// adaptive_shader::too_small_for_segments' default threshold, pixels, measured on the standard scenes
// (docs/shading.md, "Where each level pays"): the best on a Cortex-M0 lies at 48-64, on x86-64
// at 16-32 (64-bit products cost the M0 libgcc calls, so its bound costs more); one value for every
// CPU, since it changes pixels and results are the same on all of them. Q3D_ADAPTIVE_SEGMENT_MIN_INTERIOR
// overrides it at compile time (how the measurement sweeps it; set_segment_min_interior at run time).
#ifndef Q3D_ADAPTIVE_SEGMENT_MIN_INTERIOR
#define Q3D_ADAPTIVE_SEGMENT_MIN_INTERIOR 32
#endif
inline constexpr int default_segment_min_interior = Q3D_ADAPTIVE_SEGMENT_MIN_INTERIOR;

// adaptive_shader::freeze_min_pixels' default threshold, pixels (the triangle's area): below it
// the per-pixel normalisations a frozen triangle saves cost less than freezing it (docs/shading.md,
// "One L and H per triangle"). Q3D_ADAPTIVE_FREEZE_MIN_PIXELS overrides it at compile time.
#ifndef Q3D_ADAPTIVE_FREEZE_MIN_PIXELS
#define Q3D_ADAPTIVE_FREEZE_MIN_PIXELS 16
#endif
inline constexpr int default_freeze_min_pixels = Q3D_ADAPTIVE_FREEZE_MIN_PIXELS;

// adaptive_shader::whole_min_pixels' default, pixels (the triangle's area): below it a triangle is
// drawn by levels (b) and (c) without level (a)'s decision (exact, unless it is large enough for the
// segment bound, segment_min_interior, or takes the 3x3 form of several lights). That decision (the
// quick tests, sometimes the split bound or whole_triangle_error) costs a Cortex-M0 ~1,200
// instructions a triangle, while level (a) saves ~230 a pixel: on the teapot's many small triangles
// the decision costs more than it saves. Measured on the standard scenes (docs/shading.md, "Where
// each level pays"): 16 is the best single value on the M0 at 4 LSB (at 1 LSB, where fewer
// triangles qualify, 24-32). Speed only: the exact level is always within the budget.
// Q3D_ADAPTIVE_WHOLE_MIN_PIXELS overrides it at compile time (how the measurement sweeps it);
// set_whole_min_pixels at run time.
#ifndef Q3D_ADAPTIVE_WHOLE_MIN_PIXELS
#define Q3D_ADAPTIVE_WHOLE_MIN_PIXELS 16
#endif
inline constexpr int default_whole_min_pixels = Q3D_ADAPTIVE_WHOLE_MIN_PIXELS;

// The three size thresholds together (draw_adaptive's tuning): which triangles skip a decision whose
// cost would not repay itself. Speed only: every setting keeps the budget.
struct adaptive_tuning {
    int segment_min_interior = default_segment_min_interior;  // set_segment_min_interior
    int freeze_min_pixels = default_freeze_min_pixels;        // set_freeze_min_pixels
    int whole_min_pixels = default_whole_min_pixels;          // set_whole_min_pixels
};

// Q3D_ADAPTIVE_LINEAR_DIFFUSE=0 builds the adaptive kernel without the 3x3 diffuse form of several
// directional lights (its second combined kernel: code, and RAM in the shader object; docs/shading.md
// measures what it saves with and without).
#ifndef Q3D_ADAPTIVE_LINEAR_DIFFUSE
#define Q3D_ADAPTIVE_LINEAR_DIFFUSE 1
#endif

template <class Target, class Depth, unsigned Features, int MaxLights = default_max_lights>
class adaptive_shader {
    static constexpr int nv_smooth = smooth_varyings<Features>;
    static constexpr bool has_whole = !needs_position(Features);
    static constexpr bool two_sided = (Features & feature_two_sided) != 0;
    // Point lights or a local viewer: a triangle may be lit with one L and H (adaptive_freeze.hpp).
    // Two-sided lighting with a local viewer is always exact (facing_side), so never frozen.
    static constexpr bool can_freeze =
        needs_position(Features) && !(two_sided && (Features & feature_local_viewer) != 0);
    static constexpr unsigned frozen_features = frozen_features_of(Features);
    // Two or more directional lights and nothing else: a triangle lit all over by every light may take
    // the diffuse sum as one 3x3 product (linear_diffuse.hpp). MaxLights 1 carries no such kernel,
    // nor does a build with Q3D_ADAPTIVE_LINEAR_DIFFUSE=0.
    static constexpr bool can_linear =
        Q3D_ADAPTIVE_LINEAR_DIFFUSE != 0 && !needs_position(Features) && MaxLights >= 2;
    enum class path : std::uint8_t { exact, frozen, linear };  // which kernel draws levels (b) and (c)

public:
    static constexpr bool uses_depth = has_depth<Depth>;  // no depth plane without a depth buffer
    using pixel_type = typename Target::pixel_type;
    using kernel = combined_shader<Target, Depth, Features, MaxLights>;
    // budget_q8: LSB << 8; k_max: the longest segments allowed (0..max_segment_k).
    adaptive_shader(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec,
                    std::uint32_t budget_q8, int k_max = 6)
        : kernel_(t, d, lt, spec, 0), gouraud_(t, d), frozen_(t, d, lt, spec), linear_(t, d, lt, spec, budget_q8),
          lt_(&lt), spec_(&spec), budget_(budget_q8),
          k_max_(k_max < 0 ? 0 : (k_max > max_segment_k ? max_segment_k : k_max)) {
        if constexpr ((Features & feature_specular) != 0) noise_.table15 = table_error15(lt.shininess, spec.bits());
        if constexpr (has_whole) whole_tests_.prepare(lt, (Features & feature_specular) != 0, noise_, budget_q8);
        else own_powers_.prepare(lt.shininess);
    }

    // The pipeline's triangle hook (geometry/pipeline.hpp), before clipping: the mesh's own vertices.
    template <int NV>
    bool clip_triangle(const clip_vertex<NV>* v) {
        if constexpr (has_whole) {
            for (int j = 0; j < 3; ++j)
                for (int c = 0; c < 6; ++c) mesh_v_[j][c] = v[j].v[c];
            whole_known_ = false;
        }
        return true;
    }
    struct triangle_hook_type {
        adaptive_shader* s;
        template <int NV>
        bool operator()(std::uint32_t, std::uint32_t, std::uint32_t, const clip_vertex<NV>* v) const {
            return s->clip_triangle(v);
        }
    };
    [[nodiscard]] triangle_hook_type triangle_hook() { return {this}; }

    // The rasterizer's hook: once per rasterized triangle, before its first span; area2, its twice
    // signed area (subpixel^2), as the rasterizer's set-up computes it (triangle_area2).
    template <int NV>
    void begin_triangle(const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c) {
        begin_triangle(a, b, c, triangle_area2(a, b, c));
    }
    template <int NV>
    void begin_triangle(const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c,
                        std::int64_t area2) {
        area2_ = area2 < 0 ? -area2 : area2;
        const screen_vertex<NV>* v[3] = {&a, &b, &c};
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                tri_.n[j][i] = v[j]->v[i];
                if constexpr (needs_position(Features)) tri_.p[j][i] = v[j]->v[3 + i];
            }
        pending_ = true;
        whole_ = false;
        if constexpr (can_freeze) frozen_.on = false;
        if constexpr (can_linear) linear_.on = false;
        if constexpr (two_sided) {
            // The bounds are for one lighting function over the triangle: the front's, or with every
            // normal flipped the back's (the same bounds of the negated normals); where the flip may
            // fall inside the triangle, exact lighting.
            const int side = facing_side(v);
            if (side == 0) {
                set_length(1);
                pending_ = false;
                return;
            }
            back_ = side < 0;
            if (back_)
                for (int j = 0; j < 3; ++j)
                    for (int i = 0; i < 3; ++i) tri_.n[j][i] = -tri_.n[j][i];
        }
        if constexpr (has_whole) {
            if (budget_ != 0 && !area_below(tuning_.whole_min_pixels) && mesh_vertices(v)) {
                if (!whole_known_) {
                    whole_fits_ = whole_level_fits();
                    whole_known_ = true;
                }
                whole_ = whole_fits_;
            }
        }
        if constexpr (can_freeze) frozen_.on = budget_ != 0 && !area_below(tuning_.freeze_min_pixels) && freeze();
        if constexpr (can_linear) linear_.on = !whole_ && linear_.possible && lit_everywhere(*lt_, tri_.n);
        if (!whole_ && too_small_for_segments(a, b, c)) {
            set_length(1);  // level (c) without the segment bound
            pending_ = false;
        }
    }
    // The subpixel bits of the rasterizer's vertices (raster_config::sub_bits; draw_adaptive sets it),
    // for the size test below.
    void set_sub_bits(int sub_bits) { sub_bits_ = sub_bits; }
    // The size below which a triangle that is not drawn whole goes exact without the segment bound
    // (pixels inside its spans' ends, estimated; 0: every triangle computes the bound).
    void set_segment_min_interior(int pixels) { tuning_.segment_min_interior = pixels; }
    // The area, pixels, below which a triangle is never frozen (0: every triangle is tried).
    void set_freeze_min_pixels(int pixels) { tuning_.freeze_min_pixels = pixels; }
    // The area, pixels, below which a triangle goes exact without level (a)'s decision (0: every mesh
    // triangle is tried for level (a)).
    void set_whole_min_pixels(int pixels) { tuning_.whole_min_pixels = pixels; }
    void set_tuning(const adaptive_tuning& t) { tuning_ = t; }

    // The rasterizer's window (rasterize.hpp, span_window): with directional lights and a viewer at
    // infinity a span carries the 3 varyings its triangle reads, from first_varying(): the vertex
    // lighting (v[3..5]) at level (a), else the normal (v[0..2]). With point lights or a local viewer
    // all 6 (normal and position). A span of all 6 (a caller that does not ask first_varying) is
    // sliced here instead.
    static constexpr int span_varyings = has_whole ? 3 : adaptive_varyings<Features>;
    [[nodiscard]] int first_varying() const { return whole_ ? 3 : 0; }

    template <int NV>
    void operator()(const span<NV>& s) {
        if constexpr (has_whole) {
            if (whole_) {
                gouraud_(window<3>(s, 3));
                return;
            }
        }
        if constexpr (can_freeze) {
            if (frozen_.on) {
                draw_frozen(s);
                return;
            }
        }
        if constexpr (can_linear) {
            if (linear_.on) {
                draw_linear(s);
                return;
            }
        }
        draw_segments<path::exact>(kernel_, window<nv_smooth>(s, 0));
    }
    // The rasterizer's (rasterize.hpp), after begin_triangle: the varyings of the window this
    // triangle's spans read, the normal alone when frozen, else all of it (the vertex lighting at
    // level (a); the normal, and with point lights or a local viewer the position): no planes for the
    // others. Counted from first_varying(), as rasterize.hpp's window contract has it: a caller that
    // does not ask first_varying must not apply this mask to the 6 varyings.
    [[nodiscard]] std::uint32_t varyings_used() const {
        return frozen_triangle() ? 0x7u : (1u << span_varyings) - 1u;
    }
    // Whether the current triangle is lit with one L and H (adaptive_freeze.hpp).
    [[nodiscard]] bool frozen_triangle() const {
        if constexpr (can_freeze) return frozen_.on;
        else return false;
    }
    // Whether the current triangle's diffuse sum is the 3x3 product (linear_diffuse.hpp).
    [[nodiscard]] bool linear_triangle() const {
        if constexpr (can_linear) return linear_.on;
        else return false;
    }
    // The level of the current triangle: whether it is interpolated whole (level (a)).
    [[nodiscard]] bool whole_triangle() const { return whole_; }
    // The k of the triangle's power-of-two segments (floor(log2 L_max)); 0: exact lighting.
    [[nodiscard]] int k() const { return k_; }
    // The longest segment the budget allows on the current triangle, pixels (1: exact lighting).
    [[nodiscard]] std::uint32_t segment_length() const { return length_; }

private:
    // Levels (b) and (c) of a span with kernel `kern`: the exact one; the frozen one with the frozen
    // lighting and what the freeze left of the budget; or the linear one with what its error left.
    // Forced inline, so that the exact path compiles as it did with one kernel; the lighting and
    // budget are read only where the segment length is computed (read per span, they cost a
    // directional bunny frame 0.1 M, x86-64 callgrind). The bounds are those of the exact lighting
    // (F: the features without feature_linear_diffuse).
    template <path P, class Kernel, int M>
    [[gnu::always_inline]] void draw_segments(Kernel& kern, const span<M>& sm) {
        constexpr unsigned F = P == path::frozen ? frozen_features : Features;
        const int n = sm.x1 - sm.x0;
        if (n <= 2) {  // both pixels would be segment ends: the exact path, without segment set-up
            draw_exact<F>(kern, sm);
            return;
        }
        if (pending_) {
            const lighting<MaxLights>& lt = lighting_of<P>();
            set_length(cannot_pay<F>(sm, lt, budget_of<P>()) ? 1u : pick_length<F>(sm, lt, budget_of<P>()));
            pending_ = false;
        }
        if (length_ < 2) {  // L_max < 2: the exact path (level (c))
            draw_exact<F>(kern, sm);
            return;
        }
        kern.set_k(static_cast<std::uint32_t>(n - 1) <= length_ ? max_segment_k : k_);  // one segment or 2^k ones
        kern(sm);
    }
    // Level (c), every pixel evaluated: combined_shader::exact (phong_shader's loop on the directional
    // fast path); with point lights or a local viewer the kernel itself at k = 0, whose loop is then
    // inlined here (through exact() it measured 0.1 M dearer a bunny frame, x86-64 callgrind).
    template <unsigned F, class Kernel, int M>
    static void draw_exact(Kernel& kern, const span<M>& sm) {
        if constexpr (needs_position(F)) {
            kern.set_k(0);
            kern(sm);
        } else {
            kern.exact(sm);
        }
    }
    // A frozen triangle's span, out of line: inlined beside the exact path it slows that path's
    // register allocation (teapot, point light, 4 LSB: 15.77 M inlined, 15.71 M; x86-64 callgrind).
    template <int NV>
    [[gnu::noinline]] void draw_frozen(const span<NV>& s) {
        draw_segments<path::frozen>(frozen_.kernel, window<3>(s, 0));
    }
    // A linear triangle's span, out of line as draw_frozen is, so that the exact path's code stays as
    // it was (inlined, it was not measured).
    template <int NV>
    [[gnu::noinline]] void draw_linear(const span<NV>& s) {
        draw_segments<path::linear>(linear_.kernel, window<3>(s, 0));
    }
    template <path P>
    [[nodiscard]] const lighting<MaxLights>& lighting_of() const {
        if constexpr (P == path::frozen) return frozen_.lights.lt;
        else return *lt_;
    }
    template <path P>
    [[nodiscard]] std::uint32_t budget_of() const {
        if constexpr (P == path::frozen) return frozen_.budget;
        else if constexpr (P == path::linear) return linear_.budget;
        else return budget_;
    }
    // Freezes the current triangle's lights where their error fits the budget (adaptive_freeze.hpp).
    bool freeze() {
        freeze_lights<Features>(*lt_, *spec_, tri_, budget_, frozen_.lights);
        if (frozen_.lights.error > budget_) return false;
        frozen_.budget = budget_ - static_cast<std::uint32_t>(frozen_.lights.error);
        frozen_.kernel.set_lighting(frozen_.lights.lt, *spec_);
        return true;
    }
    static constexpr std::uint64_t most(const std::uint64_t* a) {
        return a[0] > a[1] ? (a[0] > a[2] ? a[0] : a[2]) : (a[1] > a[2] ? a[1] : a[2]);
    }
    // The M varyings a level reads: s itself when the rasterizer's window gave just those, else
    // varyings [from, from + M) of s.
    template <int M, int NV>
    static decltype(auto) window(const span<NV>& s, int from) {
        if constexpr (NV == M) {
            (void)from;
            return (s);
        } else {
            return slice<M>(s, from);
        }
    }
    // Varyings [from, from + M) of s as a span of M varyings. Element by element (a fold), not a
    // loop: GCC turns the loop into two memcpy calls, ~70 instructions a span on a Cortex-M0.
    template <int M, int NV>
    static span<M> slice(const span<NV>& s, int from) {
        return slice_of<M>(s, from, std::make_integer_sequence<int, M>{});
    }
    template <int M, int NV, int... I>
    static span<M> slice_of(const span<NV>& s, int from, std::integer_sequence<int, I...>) {
        span<M> r;
        r.y = s.y;
        r.x0 = s.x0;
        r.x1 = s.x1;
        r.z = s.z;
        r.dz = s.dz;
        ((r.v[I] = s.v[from + I], r.dv[I] = s.dv[from + I]), ...);
        return r;
    }
    // Two-sided lighting (evaluate.hpp: a normal is negated where u.z < 0, viewer at infinity): +1
    // when every vertex normal has z >= 1 (so has every interpolated normal: no pixel flips), -1 when
    // every one has z <= -4 (every pixel flips, with a margin for the planes' and unit_of's rounding),
    // else 0. With a local viewer the flip depends on the position: 0.
    template <int NV>
    static int facing_side(const screen_vertex<NV>* const v[3]) {
        if constexpr ((Features & feature_local_viewer) != 0) {
            (void)v;
            return 0;
        } else {
            const std::int32_t z0 = v[0]->v[2], z1 = v[1]->v[2], z2 = v[2]->v[2];
            if (z0 >= 1 && z1 >= 1 && z2 >= 1) return 1;
            if (z0 <= -4 && z1 <= -4 && z2 <= -4) return -1;
            return 0;
        }
    }
    // Whether every vertex of a rasterized triangle is one of the mesh triangle's (not clipped). An
    // unclipped triangle arrives in the mesh's order: that is tried first, without branches per value.
    template <int NV>
    bool mesh_vertices(const screen_vertex<NV>* const v[3]) const {
        if (same6(v[0]->v, mesh_v_[0]) && same6(v[1]->v, mesh_v_[1]) && same6(v[2]->v, mesh_v_[2])) return true;
        for (int j = 0; j < 3; ++j)
            if (!same6(v[j]->v, mesh_v_[0]) && !same6(v[j]->v, mesh_v_[1]) && !same6(v[j]->v, mesh_v_[2])) return false;
        return true;
    }
    static bool same6(const std::int32_t* a, const std::int32_t* b) {
        return ((a[0] ^ b[0]) | (a[1] ^ b[1]) | (a[2] ^ b[2]) | (a[3] ^ b[3]) | (a[4] ^ b[4]) | (a[5] ^ b[5])) == 0;
    }
    // Whether a triangle has too few pixels inside its spans for segments to pay: each pixel a segment
    // interpolates saves an exact evaluation (~230 instructions on a Cortex-M0), while the segment
    // bound (triangle_weights, the turn rate, the length search) costs ~3,500 once. Estimated from
    // the triangle's area less two end pixels per row: below segment_min_interior pixels the triangle
    // goes exact (level (c)) without computing the bound. Speed only: the exact path is always
    // within budget. docs/shading.md, "Where each level pays", has the measurement.
    template <int NV>
    bool too_small_for_segments(const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c) const {
        if (tuning_.segment_min_interior <= 0) return false;
        const std::int64_t area2 = area2_;
        const std::int32_t ylo = a.y < b.y ? (a.y < c.y ? a.y : c.y) : (b.y < c.y ? b.y : c.y);
        const std::int32_t yhi = a.y > b.y ? (a.y > c.y ? a.y : c.y) : (b.y > c.y ? b.y : c.y);
        // In subpixel^2 units: area - 2 * rows, against segment_min_interior pixels.
        const std::int64_t area = area2 / 2;
        const std::int64_t ends = (std::int64_t(yhi - ylo) * 2) << sub_bits_;
        return area - ends < (std::int64_t(tuning_.segment_min_interior) << (2 * sub_bits_));
    }
    // Whether a triangle's area is below `pixels` (begin_triangle: below tuning_.whole_min_pixels no
    // level (a), below tuning_.freeze_min_pixels no freeze).
    bool area_below(int pixels) const {
        return pixels > 0 && area2_ < (std::int64_t(pixels) << (2 * sub_bits_ + 1));
    }
    void set_length(std::uint32_t len) {
        length_ = len;
        k_ = 0;
        while (k_ < max_segment_k && (2u << k_) <= len) ++k_;
    }
    // Per triangle, out of line (inlined, it lengthens the per-span path: ./build.sh m0-profile).
    // A cheap lower bound of what triangle_weights and pick_length would compute (~30 operations a
    // light): the turn rate is at least |dN/dx| (|N| <= 1 over the triangle); w2 at least 37/32 * kd
    // of every light lit at some vertex (N.L has the sign of a linear function for directional
    // lights, and the cone bound's range holds the vertex values for point lights), plus the
    // specular weight at the largest vertex N.H (per-draw table, entry floor(64 t): the weight grows
    // with t); w1 at least kd of every light whose N.L changes sign between vertices (a terminator);
    // per channel. When even that fails a 2-pixel segment, the full bound (~2-3k operations) would
    // too: the triangle goes the exact way without computing it. The exact path is always within
    // budget, so this shortcut can only cost speed, never accuracy.
    template <unsigned F, int NV>
    [[gnu::noinline]] bool cannot_pay(const span<NV>& s, const lighting<MaxLights>& lt, std::uint32_t budget) const {
        constexpr bool spec_lo = (F & feature_specular) != 0 && (F & feature_local_viewer) == 0;
        std::uint64_t w2lo[3] = {0, 0, 0}, w1lo[3] = {0, 0, 0};  // 8.8 LSB, per channel
        for (int i = 0; i < lt.dir_count; ++i) {
            const light_term& t = lt.dir[i];
            std::int32_t lo = INT32_MAX, hi = INT32_MIN, h = INT32_MIN;  // vertex N.L range, max N.H (2.28)
            for (int j = 0; j < 3; ++j) {
                const std::int32_t* n = tri_.n[j];
                const std::int32_t d = t.l.x.raw() * n[0] + t.l.y.raw() * n[1] + t.l.z.raw() * n[2];
                lo = d < lo ? d : lo;
                hi = d > hi ? d : hi;
                if constexpr (spec_lo) {
                    const std::int32_t e = t.h.x.raw() * n[0] + t.h.y.raw() * n[1] + t.h.z.raw() * n[2];
                    h = e > h ? e : h;
                }
            }
            if (hi <= 0) continue;  // unlit at every vertex: unlit everywhere
            for (int c = 0; c < 3; ++c) w2lo[c] += detail::diffuse_curvature(t.kd[c]);
            if (lo < 0)  // the terminator crosses: a kink
                for (int c = 0; c < 3; ++c) w1lo[c] += t.kd[c];
            if constexpr (spec_lo) {
                const std::uint32_t bin = h <= 0 ? 0u : (h >= (64 << 22) ? 64u : static_cast<std::uint32_t>(h >> 22));
                if (h > 0) {
                    const auto lo_weight = static_cast<std::uint32_t>(powers().curvature_lo(bin));
                    for (int c = 0; c < 3; ++c) w2lo[c] += detail::mul_shr15(t.ks[c], lo_weight);
                }
            }
        }
        if constexpr ((F & feature_point_lights) != 0) {
            // The sign of N.L at each vertex, exact: n_j . (P_light - p_j), positions in varying units.
            for (int i = 0; i < lt.point_count; ++i) {
                const light_term& t = lt.point[i];
                bool lit = false, dark = false;
                for (int j = 0; j < 3; ++j) {
                    const std::int32_t* n = tri_.n[j];
                    const std::int32_t* q = tri_.p[j];
                    const std::int64_t d = std::int64_t(n[0]) * ((t.p[0] >> 8) - q[0]) +
                                           std::int64_t(n[1]) * ((t.p[1] >> 8) - q[1]) +
                                           std::int64_t(n[2]) * ((t.p[2] >> 8) - q[2]);
                    lit = lit || d > 0;
                    dark = dark || d < 0;
                }
                if (!lit) continue;
                for (int c = 0; c < 3; ++c) w2lo[c] += detail::diffuse_curvature(t.kd[c]);
                if (dark)
                    for (int c = 0; c < 3; ++c) w1lo[c] += t.kd[c];
            }
        }
        // w >= |D| (2^-30 units per component, |N| <= 1): back to the 2^-16 rad units of segment_fits.
        const std::uint64_t d2 = std::uint64_t(std::int64_t(s.dv[0]) * s.dv[0]) +
                                 std::uint64_t(std::int64_t(s.dv[1]) * s.dv[1]) +
                                 std::uint64_t(std::int64_t(s.dv[2]) * s.dv[2]);
        const std::uint64_t w = approx_sqrt64(d2) >> 14;
        if (w >= (1u << 16)) return true;
        return !segment_fits(2, static_cast<std::uint32_t>(w), most(w2lo), most(w1lo), budget);
    }
    // Level (a) for the recorded mesh triangle: the quick tests first (adaptive_whole.hpp: upper
    // bounds that accept, the curvature one's and the split one's; a lower bound of the curvature
    // bound that rejects), whole_triangle_error (~4k operations) only where none decides.
    bool whole_level_fits() const {
        constexpr bool spec = (Features & feature_specular) != 0;
        const std::int32_t* n[3] = {mesh_v_[0], mesh_v_[1], mesh_v_[2]};
        std::int32_t flipped[3][3];  // two-sided, seen from the back: the bounds of the negated normals
        if constexpr (two_sided) {
            if (back_)
                for (int j = 0; j < 3; ++j) {
                    for (int i = 0; i < 3; ++i) flipped[j][i] = -mesh_v_[j][i];
                    n[j] = flipped[j];
                }
        }
        whole_geometry<MaxLights> g;
        if (measure_whole(*lt_, n, g)) {
            if (whole_tests_.fits(*lt_, g)) return true;  // first: the split bound may accept what cannot_fit rejects
            if (whole_tests_.cannot_fit(*lt_, g)) return false;
        }
        return whole_triangle_error(*lt_, spec, noise_, n) <= budget_;
    }
    template <unsigned F, int NV>
    [[gnu::noinline]] std::uint32_t pick_length(const span<NV>& s, const lighting<MaxLights>& lt, std::uint32_t budget) const {
        const triangle_bound b = triangle_weights<F>(lt, *spec_, tri_);
        const std::int32_t dn[3] = {s.dv[0], s.dv[1], s.dv[2]};
        std::uint64_t w = normal_turn_rate(dn, b.nmin);
        if constexpr (needs_position(F)) {
            if (b.points) {
                const std::int32_t dp[3] = {s.dv[3], s.dv[4], s.dv[5]};
                w += (std::uint64_t(point_turn_rate(dp, b.dist_min)) * b.gain_q8 + 255) >> 8;
            }
        }
        if (b.w.fixed >= budget) return 1;  // the gate's jump and the noise alone use the budget up
        return choose_length(w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w), b.w.w2, b.w.w1,
                             budget - static_cast<std::uint32_t>(b.w.fixed), k_max_);
    }
    // The frozen triangles' kernel and lighting (adaptive_freeze.hpp); nothing without point lights
    // or a local viewer.
    struct frozen_part {
        frozen_lights<MaxLights> lights;
        combined_shader<Target, Depth, frozen_features, MaxLights> kernel;
        std::uint32_t budget = 0;  // what the freeze leaves of the budget
        bool on = false;           // the current triangle is frozen
        frozen_part(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec)
            : lights(frozen_base(lt)), kernel(t, d, lights.lt, spec, 0) {}
    };
    struct no_frozen_part {
        no_frozen_part(Target&, Depth*, const lighting<MaxLights>&, const specular_table&) {}
    };
    // The linear triangles' kernel (linear_diffuse.hpp); nothing with point lights, a local viewer or
    // MaxLights 1.
    struct linear_part {
        combined_shader<Target, Depth, Features | feature_linear_diffuse, MaxLights> kernel;
        std::uint32_t budget = 0;  // what the 3x3 form's error leaves of the budget
        bool possible = false;     // this draw: 2+ lights, the form fits 32 bits, the budget exceeds its error
        bool on = false;           // the current triangle is linear
        linear_part(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec,
                    std::uint32_t budget_q8)
            : kernel(t, d, lt, spec, 0) {
            const std::uint32_t e = linear_diffuse_error_q8(lt);
            possible = lt.dir_count >= 2 && linear_diffuse_fits(lt) && budget_q8 > e;
            budget = possible ? budget_q8 - e : 0u;
        }
    };
    struct no_linear_part {
        no_linear_part(Target&, Depth*, const lighting<MaxLights>&, const specular_table&, std::uint32_t) {}
    };
    kernel kernel_;
    gouraud_shader<Target, Depth> gouraud_;
    std::conditional_t<can_freeze, frozen_part, no_frozen_part> frozen_;
    std::conditional_t<can_linear, linear_part, no_linear_part> linear_;
    const lighting<MaxLights>* lt_;
    const specular_table* spec_;
    std::uint32_t budget_;
    int k_max_;
    eval_noise noise_{};
    triangle_record tri_{};             // the rasterized triangle
    std::int32_t mesh_v_[3][6]{};       // the mesh triangle's vertex varyings (level (a))
    bool pending_ = true;               // the segment length is still to be computed
    bool back_ = false;                 // two-sided: the triangle is lit as its back (normals negated)
    bool whole_ = false, whole_fits_ = false, whole_known_ = false;
    std::uint32_t length_ = 1;
    std::int64_t area2_ = 0;            // twice the rasterized triangle's area, subpixel^2
    int k_ = 0;
    int sub_bits_ = 4;
    adaptive_tuning tuning_{};          // the size thresholds, pixels (too_small_for_segments, begin_triangle)
    struct no_whole_tests {};
    struct no_powers {};
    std::conditional_t<has_whole, whole_tests<MaxLights>, no_whole_tests> whole_tests_{};  // level (a)'s quick tests
    // The powers of t at t = b / 64 for cannot_pay's specular weight (the lower bound of
    // spec_curvature15, not rounded up: it grows with t, so entry floor(64 t) bounds it from below at
    // t): level (a)'s quick tests' when they exist, else the shader's own.
    std::conditional_t<has_whole, no_powers, spec_powers> own_powers_{};
    [[nodiscard]] const spec_powers& powers() const {
        if constexpr (has_whole) return whole_tests_.powers();
        else return own_powers_;
    }
};

} // namespace q3d::shade
