// host_sim/render/reduction.cpp - see reduction.hpp.
#include "render/reduction.hpp"

#include <cmath>

#include "image/metrics.hpp"
#include "mesh_io/closed.hpp"
#include "q3d/geometry/fit.hpp"

namespace q3d::sim {

render_options reduction_view(const host_mesh& full) {
    render_options o;
    o.shading = shading_mode::gouraud;
    o.width = o.height = 240;
    o.camera.framed = true;
    o.camera.yaw = default_mesh_yaw;
    o.camera.pitch = default_mesh_pitch;
    const bool open = !is_closed(full);
    o.cull_back = !open;
    o.two_sided = open;
    return o;
}

bool reduction_psnr(const host_mesh& full, const std::vector<std::uint16_t>& indices, const render_options& view,
                    double size_share, double& psnr_db, std::string& err) {
    render_options o = view;
    if (size_share < 1.0) {
        // lib/'s fit (q3d/geometry/fit.hpp) puts the eye at sqrt(1 + (cot(fov / 2) / fill)^2) radii for
        // a silhouette spanning `fill` of the side: the same with fill = default_fill * s.
        const double t = std::tan(o.camera.fov * 3.14159265358979323846 / 360.0) * default_fill * size_share;
        o.camera.distance = std::sqrt(1.0 + t * t) / t;
    }
    host_mesh reduced = full;
    reduced.indices = indices;
    image_rgb a, b;
    if (!render(full, o, a, err) || !render(reduced, o, b, err)) return false;
    psnr_db = compare(a, b).psnr_db;
    return true;
}

} // namespace q3d::sim
