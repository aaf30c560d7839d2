// Calls into the compiled library, not only its headers: prepare() reaches look_at and perspective
// (lib/src/geometry) and the rotations and sine table (lib/src/math), so this links only when the
// consumed q3d::q3d really carries its archive. Renders the built-in cube with Gouraud into 32x32.
#include <cstdint>

#include "q3d/meshes/cube.hpp"
#include "q3d/scene.hpp"

bool library_calls_ok() {
    static q3d::rgb565 px[32 * 32];
    static std::uint16_t z[32 * 32];
    static q3d::scene<1, 0> sc;
    sc.model = q3d::meshes::cube();
    sc.material.specular = {0, 0, 0};
    sc.yaw = q3d::degrees(30);
    q3d::framebuffer<q3d::rgb565> fb(px, 32, 32);
    q3d::depth_buffer db(z, 32, 32);
    db.clear();
    if (q3d::prepare(sc, 32, 32) != q3d::status::ok) return false;
    if (q3d::draw<q3d::shading::gouraud>(sc, fb, &db) != q3d::status::ok) return false;
    int lit = 0;
    for (q3d::rgb565 p : px) lit += p.v != 0;
    return lit > 200 && lit < 32 * 32;  // the framed cube covers part of the frame
}
