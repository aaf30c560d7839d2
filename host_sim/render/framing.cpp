// host_sim/render/framing.cpp - see framing.hpp.
#include "render/framing.hpp"

#include <cmath>

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/fit.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"
#include "render/principal.hpp"

namespace q3d::sim {

namespace {

q16_16 qd(double v) { return q16_16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536.0))); }

binary_angle binary_angle_of(double deg) {
    const double turns = deg / 360.0 - std::floor(deg / 360.0);
    return static_cast<binary_angle>(static_cast<std::uint32_t>(std::lround(turns * 65536.0)) & 0xFFFFu);
}

mat4 turn_about(int axis, std::uint16_t turn) {
    return axis == 0 ? rotation_x(turn) : axis == 2 ? rotation_z(turn) : rotation_y(turn);
}

} // namespace

bool frame_view(const q3d::mesh& m, const camera_params& c, std::uint16_t turn, int axis, int width, int height,
                framed_view& out, std::string& err) {
    bounding_sphere b{};
    framing f{};
    const binary_angle fov = binary_angle_of(c.fov);
    const q16_16 aspect = q16_16::ratio(width, height);
    if (mesh_bounding_sphere(m, b) != status::ok || frame_mesh(b, fov, aspect, qd(default_fill), f) != status::ok) {
        err = "the mesh has no extent (all vertices within half a q2_14 step of one point): nothing to frame";
        return false;
    }
    if (c.distance > 0) {  // the user's distance; the depth range follows it as frame_mesh's does
        f.distance = qd(c.distance);
        f.near_plane = qd(c.distance > 1.0 ? (c.distance - 1.0) / 2 : 0.01);
        f.far_plane = qd(c.distance + 2.0);
    }
    mat4 view{}, proj{};
    const q16_16 zero = q16_16::from_int(0);
    if (look_at({zero, zero, f.distance}, {zero, zero, zero}, {zero, q16_16::one(), zero}, view) != status::ok ||
        perspective(fov, aspect, f.near_plane, f.far_plane, proj) != status::ok) {
        err = "the camera cannot be set up (distance " + std::to_string(f.distance.raw() / 65536.0) + " radii, fov " +
              std::to_string(c.fov) + " degrees)";
        return false;
    }
    const mat4 orbit = rotation_z(binary_angle_of(c.roll)) * rotation_x(binary_angle_of(c.pitch)) *
                       rotation_y(binary_angle_of(-c.yaw));
    const mat4 face = c.face_thin ? face_on_turn(m) : identity4();
    out.xf = make_fitted_transform(f, orbit * (turn_about(axis, turn) * face), view, proj);
    out.eye_distance = f.distance.raw() / 65536.0;
    return true;
}

} // namespace q3d::sim
