// q3d/geometry/frame_vertex.hpp - the vertex stage done once per vertex per frame.
//
// A frame_vertex holds everything the draw loop needs of one mesh vertex: what the vertex hook
// returned (clip position and varyings), its outcode against the six view-volume planes and, when no
// plane cuts it, its projected screen position and depth. prepare_vertices fills one per mesh vertex
// (caller-owned array, mesh.vertex_count entries), so transform, outcode and projection run once per
// vertex instead of once per triangle corner, and a triangle whose three codes are 0 reaches
// back-face culling and the rasterizer without any further division (pipeline.hpp).
//
// Deferred varyings: a vertex hook that also has position(i) -> vec4_16 and varyings(i, std::int32_t*
// v) (has_deferred_varyings; the shading modes' hooks do) is asked only for the clip position here;
// its varyings (the normal's normalisation, the vertex lighting: most of a vertex's cost) are filled in
// by need_varyings when a triangle through the vertex is drawn (past trivial reject and culling), so
// the vertices of back-facing and off-screen triangles, about half of a closed mesh's, never pay for
// them. The values are the hook's, whenever they are computed: images do not change.
//
// RAM: sizeof(frame_vertex<NV>) = 28 + 4*NV bytes rounded up to 4 (32 at NV = 0, 40 at NV = 3, 52 at
// NV = 6): the bunny's 1,839 vertices at NV = 3 take 73,560 bytes (docs/performance.md).
// Results: bit-identical to projecting at every corner (the same functions, run once).
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/viewport.hpp"
#include "q3d/mesh.hpp"

namespace q3d {

// The code bit set when W <= 0 with no plane cutting the vertex (only W = Z = X = Y = 0): such a
// vertex cannot be projected, and a triangle through it is not drawn (as project_vertex decides).
inline constexpr std::uint8_t code_unprojectable = 0x80;
// The six plane bits (near, far, left, right, bottom, top: viewport.hpp's order).
inline constexpr std::uint8_t code_planes = 0x3F;

template <int NV>
struct frame_vertex {
    clip_vertex<NV> clip;        // the vertex hook's result
    std::int32_t x = 0, y = 0;   // screen position, subpixel units (valid when code == 0)
    std::uint16_t z = 0;         // depth (valid when code == 0)
    std::uint8_t code = 0;       // outcode bits (code_planes) | code_unprojectable
    std::uint8_t pending = 0;    // 1: clip.v not computed yet (deferred varyings; in the padding byte)
};

// Whether a vertex hook can give the clip position alone and the varyings later (see above).
template <class V, class = void>
struct has_deferred_varyings : std::false_type {};
template <class V>
struct has_deferred_varyings<
    V, std::void_t<decltype(std::declval<const V&>().position(0u)),
                   decltype(std::declval<const V&>().varyings(0u, static_cast<std::int32_t*>(nullptr)))>>
    : std::true_type {};

// The per-draw constants of the vertex stage.
struct vertex_stage {
    viewport vp;
    guard_band guard;
    int sub_bits = 0;
    projection32 proj;  // make_projection32(vp, sub_bits)
};

// Outcode and (when inside every plane) projection of one vertex.
template <int NV>
constexpr void finish_vertex(const vertex_stage& vs, frame_vertex<NV>& fv) {
    fv.code = static_cast<std::uint8_t>(view_outcode(vs.vp, vs.guard, fv.clip.pos));
    screen_position p{};
    if (fv.code != 0) return;
    if (!project_position(fv.clip.pos, vs.proj, p)) fv.code = code_unprojectable;
    fv.x = p.x;
    fv.y = p.y;
    fv.z = p.z;
}

// vertex(i) for every vertex of m, in index order, with its outcode and projection, into out[0..n).
// With a deferring hook only the positions: the varyings wait for need_varyings.
template <int NV, class VertexFn>
constexpr void prepare_vertices(const mesh& m, const vertex_stage& vs, VertexFn& vertex, frame_vertex<NV>* out) {
    for (std::uint32_t i = 0; i < m.vertex_count; ++i) {
        if constexpr (has_deferred_varyings<std::remove_reference_t<VertexFn>>::value && NV > 0) {
            out[i].clip.pos = vertex.position(i);
            out[i].pending = 1;
        } else {
            out[i].clip = vertex(i);
            out[i].pending = 0;
        }
        finish_vertex(vs, out[i]);
    }
}

// The varyings of the three vertices idx[0..3) of a triangle about to be drawn, where still pending.
template <int NV, class VertexFn>
constexpr void need_varyings(const std::uint16_t* idx, VertexFn& vertex, frame_vertex<NV>* fv) {
    if constexpr (has_deferred_varyings<std::remove_reference_t<VertexFn>>::value && NV > 0) {
        for (int k = 0; k < 3; ++k) {
            frame_vertex<NV>& v = fv[idx[k]];
            if (v.pending == 0) continue;
            vertex.varyings(std::uint32_t(idx[k]), v.clip.v);
            v.pending = 0;
        }
    }
}

// The screen vertex of a prepared vertex with code 0.
template <int NV>
[[nodiscard]] constexpr screen_vertex<NV> screen_of(const frame_vertex<NV>& fv) {
    return make_screen_vertex<NV>(screen_position{fv.x, fv.y, fv.z}, fv.clip.v);
}

} // namespace q3d
