// host_sim/render/framing.hpp - the viewer's orbit camera: frame a mesh's bounding sphere (lib/'s
// q3d/geometry/fit.hpp) from a yaw, pitch and roll, at a distance in multiples of the bounding radius.
//
// The fit reads the mesh's q2_14 positions only, never mesh.scale, so the image does not depend on the
// file's units. model = R_view * R_turn * R_face * fit: the bounding sphere becomes the unit sphere at
// the origin, turned face-on when face_thin and the mesh is thin (R_face, principal.hpp; else the
// identity), by `turn` about the model's x, y or z axis, then by yaw (about y: positive moves the
// camera to the right), pitch (about x: positive looks down on the model) and roll (about the view
// axis). The eye sits at (0, 0, distance) looking at the origin with a vertical field of view `fov`.
#pragma once
#include <cstdint>
#include <string>

#include "q3d/geometry/transform.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

struct camera_params {
    bool framed = false;  // false: the built-in scenes' fixed camera (scene_setup.hpp)
    double yaw = 0, pitch = 0, roll = 0;  // degrees
    double distance = 0;  // multiples of the bounding radius; 0: the sphere fills the view (fit.hpp)
    double fov = 40;      // vertical field of view, degrees (0 < fov < 180)
    bool face_thin = false;  // a thin mesh turned face-on first (principal.hpp): the default view of a --mesh
};

// The default view of a --mesh: three-quarter, from the front right and above, so a planar mesh in any
// axis plane is seen at an angle; with face_thin, relative to a thin mesh's principal axes, so a plate
// in any plane is too.
inline constexpr double default_mesh_yaw = 35, default_mesh_pitch = 30;
// The share of the narrower half of the view the bounding sphere's silhouette spans by default.
inline constexpr double default_fill = 0.96;

struct framed_view {
    draw_transform xf{};
    double eye_distance = 0;  // in bounding radii
};

// False + err for a mesh without extent or a camera lib/ cannot set up. `axis` is 0, 1, 2 for x, y, z.
bool frame_view(const q3d::mesh& m, const camera_params& c, std::uint16_t turn, int axis, int width, int height,
                framed_view& out, std::string& err);

} // namespace q3d::sim
