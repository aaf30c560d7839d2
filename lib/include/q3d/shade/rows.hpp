// q3d/shade/rows.hpp - the combined method along screen rows: shading decoupled from triangles.
//
// The per-triangle combined kernel (combined.hpp) cuts each triangle's span into 2^k-pixel segments;
// on meshes of ~25-pixel triangles its spans are 3-6 pixels, so nearly every pixel is a segment end.
// A smooth mesh's interpolated normal is continuous across the edges its triangles share, so the
// same segments can run along the screen row of one surface instead, where runs are long. Two passes
// per draw (or per band, the clip rectangle):
//   1. visibility: the rasterizer walks the mesh as every mode does, and each pixel that passes the
//      depth test stores its interpolated normal (scaled to 15 bits, unit_of's input: normalising it
//      later gives phong's normal bit for bit) and the slot of its triangle, whose three vertex
//      indices go to a table. Nothing is lit yet: a pixel a nearer triangle covers later costs a
//      store, not an evaluation.
//   2. shading, row by row: a run is a stretch of covered pixels whose neighbouring triangles share a
//      vertex (the same surface: a silhouette, an overlap or a crease with split vertices ends it).
//      Inside a run the lighting is exact at the run's ends and at every x = 0 mod 2^k, and
//      interpolated linearly in between (a shift where the segment is 2^k long, recip32 where a run
//      end cuts it), across triangle edges. k = 0 is phong pixel for pixel.
// Caller memory (rows_buffer): 8 bytes a pixel of the clip rectangle (normal 6, slot 2) and 6 bytes a
// triangle slot (rows_buffer_bytes). Lighting: directional lights and a viewer at infinity, as the
// kernels' fast path (a scene with point lights or a local viewer gets status::unsupported: the pass
// stores no positions).
// Per covered fragment: the depth test, 4 stores and the 15-bit fit (~25 operations); per shaded
// pixel: a slot compare, the ramp step and the pack; per segment end: one exact evaluation.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/geometry/pipeline.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/shade/draw_checks.hpp"
#include "q3d/shade/combined.hpp"
#include "q3d/shade/smooth.hpp"

namespace q3d::shade {

inline constexpr std::uint16_t rows_no_surface = 0xFFFFu;
inline constexpr int rows_max_slots = 0xFFFF;  // slots 0 .. 65534; 0xFFFF marks an empty pixel

// The visibility pass's memory, owned by the caller: the pixels of frame rows [y0, y0 + height),
// columns [0, width), and `capacity` triangle slots (each triangle the draw's triangle hook sees takes
// one: at most the mesh's triangle count).
struct rows_buffer {
    std::int16_t* normals = nullptr;         // 3 a pixel, row-major
    std::uint16_t* surfaces = nullptr;       // a pixel: its triangle's slot, or rows_no_surface
    std::uint16_t (*triangles)[3] = nullptr; // a slot: the triangle's vertex indices
    int width = 0, height = 0, y0 = 0;
    int capacity = 0;
};

// The bytes a rows_buffer needs for a clip rectangle of width x height pixels and `triangles` slots.
[[nodiscard]] constexpr std::size_t rows_buffer_bytes(int width, int height, int triangles) {
    return std::size_t(width) * std::size_t(height) * (3 * sizeof(std::int16_t) + sizeof(std::uint16_t)) +
           std::size_t(triangles) * 3 * sizeof(std::uint16_t);
}

namespace detail {

// Whether the buffer holds every pixel of `clip`.
[[nodiscard]] constexpr bool rows_buffer_covers(const rows_buffer& b, rect clip) {
    if (b.normals == nullptr || b.surfaces == nullptr || b.triangles == nullptr || b.capacity < 0 ||
        b.capacity > rows_max_slots || b.width < 0 || b.height < 0)
        return false;
    return clip.x0 >= 0 && clip.x1 <= b.width && clip.y0 >= b.y0 && clip.y1 <= b.y0 + b.height;
}

// Two triangles of one surface along a row: the same slot, or a shared vertex index.
[[nodiscard]] constexpr bool same_surface(const std::uint16_t* a, const std::uint16_t* b) {
    for (int i = 0; i < 3; ++i)
        if (a[i] == b[0] || a[i] == b[1] || a[i] == b[2]) return true;
    return false;
}

} // namespace detail

// Pass 1: a span shader and triangle hook that fill a rows_buffer (depth test as every kernel's).
template <class Depth>
class rows_visibility {
public:
    static constexpr bool uses_depth = has_depth<Depth>;
    rows_visibility(rows_buffer& b, Depth* d) : buf_(&b), depth_(d) {}

    // The pipeline's triangle hook: a slot for the triangle (false, and the draw's status
    // buffer_too_small, when the table is full).
    template <int NV>
    bool operator()(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<NV>*) {
        if (next_ >= buf_->capacity) {
            full_ = true;
            return false;
        }
        slot_ = static_cast<std::uint16_t>(next_++);
        std::uint16_t* t = buf_->triangles[slot_];
        t[0] = static_cast<std::uint16_t>(i0);
        t[1] = static_cast<std::uint16_t>(i1);
        t[2] = static_cast<std::uint16_t>(i2);
        return true;
    }

    template <int NV>
    void operator()(const span<NV>& s) const {
        depth_cursor<Depth> z(depth_, s);
        const std::size_t row = std::size_t(s.y - buf_->y0) * std::size_t(buf_->width);
        std::int16_t* n = buf_->normals + 3 * row;
        std::uint16_t* id = buf_->surfaces + row;
        std::uint32_t v[3] = {std::uint32_t(s.v[0]), std::uint32_t(s.v[1]), std::uint32_t(s.v[2])};
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) {
                const q3d::detail::unit_i32 f = detail::fit15(std::int32_t(v[0]), std::int32_t(v[1]), std::int32_t(v[2]));
                n[3 * x] = static_cast<std::int16_t>(f.x);
                n[3 * x + 1] = static_cast<std::int16_t>(f.y);
                n[3 * x + 2] = static_cast<std::int16_t>(f.z);
                id[x] = slot_;
            }
            for (int c = 0; c < 3; ++c) v[c] += static_cast<std::uint32_t>(s.dv[c]);
        }
    }

    [[nodiscard]] bool full() const { return full_; }

private:
    rows_buffer* buf_;
    Depth* depth_;
    int next_ = 0;
    std::uint16_t slot_ = 0;
    bool full_ = false;
};

// Pass 2: every covered pixel of `clip` shaded, runs of one surface in 2^k-pixel segments on the
// screen grid (k = 0..max_segment_k).
template <unsigned Features, int MaxLights, class Target>
class rows_shader {
    static_assert(!needs_position(Features), "the rows pass stores normals only");
    using px = typename Target::pixel_type;

public:
    rows_shader(Target& t, const rows_buffer& b, const lighting<MaxLights>& lt, const specular_table& spec, int k)
        : target_(&t), buf_(&b), light_(pixel_lighting_of(lt, spec, 0u)),
          k_(k < 0 ? 0 : (k > max_segment_k ? max_segment_k : k)) {}

    void shade(rect clip) const {
        for (int y = clip.y0; y < clip.y1; ++y) shade_row(y, clip.x0, clip.x1);
    }

private:
    void shade_row(int y, int x0, int x1) const {
        const std::size_t row = std::size_t(y - buf_->y0) * std::size_t(buf_->width);
        const std::uint16_t* id = buf_->surfaces + row;
        const std::int16_t* n = buf_->normals + 3 * row;
        run_writer<Target> out(*target_, y);
        int x = x0;
        while (x < x1) {
            if (id[x] == rows_no_surface) {
                ++x;
                continue;
            }
            const int a = x;
            while (x + 1 < x1 && id[x + 1] != rows_no_surface &&
                   (id[x + 1] == id[x] || detail::same_surface(buf_->triangles[id[x]], buf_->triangles[id[x + 1]])))
                ++x;
            shade_run(out, n, a, x);
            ++x;
        }
    }

    // The lighting at pixel x from its stored normal: phong's value (normalize_n of unit_of's fit).
    [[nodiscard]] Q3D_SHADE_HOT rgb_intensity exact(const std::int16_t* n, int x) const {
        const q3d::detail::unit_i32 u = q3d::detail::normalize_n_i32(n[3 * x], n[3 * x + 1], n[3 * x + 2]);
        return saturated(light_sum_px<Features>(light_, u));
    }

    // Pixels a..b (inclusive) of one surface: exact at a, b and every multiple of 2^k between.
    void shade_run(run_writer<Target>& out, const std::int16_t* n, int a, int b) const {
        const int seg = 1 << k_;
        rgb_intensity ia = exact(n, a);
        int p = a;
        while (p < b) {
            int q = (p | (seg - 1)) + 1;  // the next multiple of 2^k after p
            if (q > b) q = b;
            const rgb_intensity ib = exact(n, q);
            ramp(out, p, q - p, ia, ib);
            ia = ib;
            p = q;
        }
        out.put(b, pack<px>(ia));
    }

    // Pixels p .. p + len - 1 from ia towards ib (reached at p + len, not written here).
    void ramp(run_writer<Target>& out, int p, int len, rgb_intensity ia, rgb_intensity ib) const {
        std::int32_t sr = 0, sg = 0, sb = 0;
        if (len == (1 << k_)) {
            sr = step_shift(ia.r, ib.r, k_);
            sg = step_shift(ia.g, ib.g, k_);
            sb = step_shift(ia.b, ib.b, k_);
        } else if (len > 1) {
            const scaled_u16 inv = recip32(static_cast<std::uint32_t>(len));
            sr = detail::step_recip(ia.r, ib.r, inv);
            sg = detail::step_recip(ia.g, ib.g, inv);
            sb = detail::step_recip(ia.b, ib.b, inv);
        }
        for (int j = 0; j < len; ++j) {
            out.put(p + j, pack<px>(ia));
            ia.r = advance(ia.r, sr);
            ia.g = advance(ia.g, sg);
            ia.b = advance(ia.b, sb);
        }
    }

    Target* target_;
    const rows_buffer* buf_;
    pixel_lighting<MaxLights> light_;
    int k_;
};

// The combined method along rows (see the top of this file): the visibility pass, then the shading
// pass over the draw's clip rectangle. buffer: a rows_buffer covering the clip (the target, or the
// band); its slots must hold every triangle the draw does not cull (the mesh's triangle count always
// does). Depth: a depth_buffer (or no_depth: the last fragment drawn wins, as in every mode). cache:
// clip_vertex<3>, frame_vertex<3> or band_frame<3> memory, as draw_phong's. Statuses: checked_draw's;
// unsupported for point lights or a local viewer; buffer_too_small when the buffer does not cover the
// clip or its slots run out (nothing is shaded then).
template <unsigned Features, class Target, class Depth, int MaxLights, class Vertices = clip_vertex<3>>
[[nodiscard]] status draw_rows_combined(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                        const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                        Depth* depth, rows_buffer& buffer, int k, Vertices* cache = nullptr) {
    if constexpr (needs_position(Features)) {
        return status::unsupported;
    } else {
        return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) -> status {
            const rect clip = c.raster.clip;
            if (clip.x0 >= clip.x1 || clip.y0 >= clip.y1) return status::ok;
            if (!detail::rows_buffer_covers(buffer, clip)) return status::buffer_too_small;
            for (int y = clip.y0; y < clip.y1; ++y) {
                std::uint16_t* id = buffer.surfaces + std::size_t(y - buffer.y0) * std::size_t(buffer.width);
                for (int x = clip.x0; x < clip.x1; ++x) id[x] = rows_no_surface;
            }
            rows_visibility<Depth> vis(buffer, depth);
            const status s = draw_indexed<3>(m, c, smooth_vertex<Features>{&m, &st, rows_are_small(st.xf.mvp)}, vis,
                                             vis, cache);
            if (s != status::ok) return s;
            if (vis.full()) return status::buffer_too_small;
            rows_shader<Features, MaxLights, Target>(target, buffer, lt, spec, k).shade(clip);
            return status::ok;
        });
    }
}

} // namespace q3d::shade
