// host_sim/render/reduction.hpp - what a simplification or a level of detail does to the picture: the
// PSNR of the reduced triangles' render against the full mesh's, both drawn with the same camera.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/render.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// The render the reduction reports compare: 240x240, gouraud, the orbit camera of a --mesh (framing.hpp,
// default view), culling as --cull auto decides for `full`.
render_options reduction_view(const host_mesh& full);

// `full` drawn with `indices` (numbered like full's vertices, so the framing - the bounding sphere of
// the vertices - is the same) against `full` drawn whole. `size_share` (0 < s <= 1) shrinks the model to
// that share of the frame's side (the eye moves back), as a level of detail is drawn. +inf when equal.
bool reduction_psnr(const host_mesh& full, const std::vector<std::uint16_t>& indices, const render_options& view,
                    double size_share, double& psnr_db, std::string& err);

} // namespace q3d::sim
