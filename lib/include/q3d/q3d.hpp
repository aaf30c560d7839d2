// q3d/q3d.hpp - the main header: the whole public API of the firmware-linkable core, and its
// conventions, stated once here (tests/geometry/test_conventions.cpp enforces each).
//
// CONVENTIONS
//   Spaces        object (mesh q2_14 positions * scale) -> world (model) -> view (look_at) -> clip
//                 (projection) -> screen (perspective divide + viewport).
//   Handedness    World and view space are right-handed. The camera looks down -Z with +Y up and +X to
//                 the right, so a point at negative view-space z is in front of the camera.
//   Matrices      Column vectors: p' = M * p. Products apply right to left: model_view = view * model,
//                 mvp = projection * view * model (mat.hpp; storage is row-major m[row][col]).
//   Front faces   Counter-clockwise as seen by the viewer (OpenGL). Back-face culling (the default)
//                 drops clockwise ones; cull_mode is per draw (none, back, front).
//   Clip space    Visible points satisfy -W <= X <= W, -W <= Y <= W and 0 <= Z <= W (the Direct3D /
//                 Vulkan depth range). The near plane has Z = 0 -> depth 0, the far plane Z = W ->
//                 depth 65535 in the uint16 depth buffer; smaller depth is nearer. Triangles are clipped
//                 in clip space against near and far (and a guard band beyond the viewport), so a
//                 vertex behind the camera cuts its triangle, never drops or wraps it.
//   Screen        NDC y up maps to screen y down: NDC (-1, +1) is the viewport's top-left corner.
//                 Screen (0, 0) is the top-left corner of the top-left pixel; pixel (x, y) has its
//                 centre at (x + 0.5, y + 0.5).
//   Coverage      A pixel is drawn when its centre lies inside the triangle; centres exactly on an edge
//                 follow the top-left rule (left and top edges in, right and bottom out), so triangles
//                 sharing an edge neither overlap nor leave gaps.
//   Subpixels     Positions reach the rasterizer in subpixel units with sub_bits fraction bits (4 by
//                 default, 4..8); the largest viewport per setting is max_coord_range(sub_bits).
//   Fixed point   q<I, F>: value = raw / 2^F, I counting the sign bit (fixed.hpp). Rounding is to
//                 nearest, ties toward +infinity, unless a function says otherwise. Normals and unit
//                 vectors are q2_14 (normal.hpp); positions and matrices q16_16.
//   Angles        Binary angles: 65536 units per full turn, carried in uint16 so they wrap like angles.
//   Arithmetic    Integers only, results bit-identical on every target. Per-pixel paths use 32-bit
//                 operations only; per-vertex, per-triangle and per-draw setup may use 64-bit. Each
//                 header says which class each function belongs to.
//   Errors        Fallible calls return a [[nodiscard]] q3d::status; nothing aborts or throws.
//   Memory        The library allocates nothing: meshes, buffers and caches are the caller's.
//
// A frame, in brief (see the headers for every detail):
//   mat4 view, proj;  look_at(eye, target, up, view);  perspective(degrees(60), aspect, near, far, proj);
//   draw_transform xf = make_transform(mesh, model, view, proj);
//   draw_config cfg;  cfg.raster.clip = target.bounds();  cfg.width = W;  cfg.height = H;
//   draw_indexed<NV>(mesh, cfg, [&](uint32_t i) { clip_vertex<NV> v{}; v.pos = transform_vertex(xf.mvp,
//                    mesh, i); ...varyings...; return v; }, accept_all{}, span_shader);
#pragma once

#include "q3d/band.hpp"
#include "q3d/depth.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/fixed.hpp"
#include "q3d/font.hpp"
#include "q3d/lod.hpp"
#include "q3d/mat.hpp"
#include "q3d/mesh.hpp"
#include "q3d/normal.hpp"
#include "q3d/pixel.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"
#include "q3d/vec.hpp"
#include "q3d/version.hpp"

#include "q3d/math/bits.hpp"
#include "q3d/math/clamp.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/orthonormal.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/math/scaled.hpp"
#include "q3d/math/trig.hpp"

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/clip.hpp"
#include "q3d/geometry/normals.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/geometry/triangulate.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/viewport.hpp"

#include "q3d/raster/config.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/solid_shader.hpp"
#include "q3d/raster/span.hpp"

#include "q3d/shade/all.hpp"
