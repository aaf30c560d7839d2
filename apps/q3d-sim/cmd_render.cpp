// apps/q3d-sim/cmd_render.cpp - q3d-sim render: one frame of a scene or mesh file to a PNG.
#include <chrono>
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "png_out.hpp"
#include "render_setup.hpp"
#include "render/views.hpp"

namespace q3d::sim {

namespace {

const char* examples =
    "examples:\n"
    "  q3d-sim render --scene torus --shading phong -o torus.png\n"
    "  q3d-sim render --mesh model.stl --size 320x240 --format rgb565\n"
    "  q3d-sim render --scene fan --seed 7 --view overdraw -o fan-overdraw.png\n"
    "  q3d-sim render --mesh part.stl --yaw 90 --pitch 0 --distance 2.5 --fov 30\n";

} // namespace

int cmd_render(int argc, char** argv) {
    arg_parser p("render", "Render one frame of a built-in scene or a mesh file to a PNG, through lib/.");
    render_request req;
    std::string out;
    add_render_options(p, req, true);
    p.string_option("--output", "FILE.png", "where to write the PNG (default: SCENE.png)", &out, 'o');
    p.epilog(examples);
    if (auto stop = p.parse(argc, argv)) return *stop;
    if (const int rc = check_render_request(p, req); rc >= 0) return rc;
    if (out.empty()) out = request_stem(req) + ".png";

    host_mesh mesh;
    std::string err;
    if (!load_request_mesh(req, mesh, err)) return fail(err);
    const render_options opt = to_render_options(req, mesh);

    const auto t0 = std::chrono::steady_clock::now();
    bool ok = false;
    if (opt.view == view_mode::overdraw) {
        image_gray counts;
        ok = render_overdraw(mesh, opt, counts, err) && write_png(out, counts, err);
        if (ok) warn_blank(out, mesh, opt, gray_to_rgb(counts));
    } else {
        image_rgb img;
        ok = render(mesh, opt, img, err) && write_render_png(out, img, is_gray_output(opt), err);
        if (ok) warn_blank(out, mesh, opt, img);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!ok) return fail(err);
    if (!p.quiet())
        std::printf("%s: %dx%d, %u triangles, %.1f ms (render + PNG)\n", out.c_str(), opt.width, opt.height,
                    unsigned(mesh.indices.size() / 3), ms);
    return 0;
}

} // namespace q3d::sim
