// host_sim/render/framing.cpp - see framing.hpp.
#include "render/framing.hpp"

#include <algorithm>
#include <cmath>

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/math/rotation.hpp"

namespace q3d::sim {

namespace {

constexpr double pi = 3.14159265358979323846;

q16_16 qd(double v) { return q16_16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536.0))); }

std::uint16_t binary_angle_of(double deg) {
    const double turns = deg / 360.0 - std::floor(deg / 360.0);
    return static_cast<std::uint16_t>(static_cast<std::uint32_t>(std::lround(turns * 65536.0)) & 0xFFFFu);
}

mat4 turn_about(int axis, std::uint16_t turn) {
    return axis == 0 ? rotation_x(turn) : axis == 2 ? rotation_z(turn) : rotation_y(turn);
}

} // namespace

bounding_sphere bounds_of(const host_mesh& m) {
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], m.positions[i + c] / 16384.0);
            hi[c] = std::max(hi[c], m.positions[i + c] / 16384.0);
        }
    bounding_sphere b;
    if (m.positions.empty()) return b;
    b.cx = (lo[0] + hi[0]) / 2;
    b.cy = (lo[1] + hi[1]) / 2;
    b.cz = (lo[2] + hi[2]) / 2;
    double r2 = 0;
    for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3) {
        const double dx = m.positions[i] / 16384.0 - b.cx, dy = m.positions[i + 1] / 16384.0 - b.cy,
                     dz = m.positions[i + 2] / 16384.0 - b.cz;
        r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
    b.radius = std::sqrt(r2);
    return b;
}

bool frame_mesh(const host_mesh& m, const camera_params& c, std::uint16_t turn, int axis, int width, int height,
                framed_view& out, std::string& err) {
    const bounding_sphere b = bounds_of(m);
    if (!(b.radius > 1.0 / 16384)) {
        err = "the mesh has no extent (all vertices at one point): nothing to frame";
        return false;
    }
    const double aspect = double(width) / double(height);
    const double half_y = c.fov * pi / 360.0, half_x = std::atan(std::tan(half_y) * aspect);
    // Default distance: the unit sphere touches the narrower side of the view, with a 4 % margin.
    const double fit = 1.04 / std::sin(std::min(half_y, half_x));
    const double d = c.distance > 0 ? c.distance : fit;
    const mat4 view_turn = rotation_z(binary_angle_of(c.roll)) * rotation_x(binary_angle_of(c.pitch)) *
                           rotation_y(binary_angle_of(-c.yaw));
    out.model = view_turn * turn_about(axis, turn) * scale_matrix(qd(1.0 / b.radius)) *
                translation_matrix({qd(-b.cx), qd(-b.cy), qd(-b.cz)});
    out.eye_distance = d;
    // Depth range: the sphere, with the near plane kept in front of the eye when the eye is inside it.
    const double near_plane = std::max(d - 1.05, 0.02), far_plane = d + 1.05;
    if (look_at({qd(0), qd(0), qd(d)}, {qd(0), qd(0), qd(0)}, {qd(0), qd(1), qd(0)}, out.view) != status::ok ||
        perspective(binary_angle_of(c.fov), qd(aspect), qd(near_plane), qd(far_plane), out.proj) != status::ok) {
        err = "the camera cannot be set up (distance " + std::to_string(d) + " radii, fov " + std::to_string(c.fov) +
              " degrees)";
        return false;
    }
    return true;
}

} // namespace q3d::sim
