// apps/q3d-sim/cmd_demo.cpp - bare q3d-sim: the teapot, lit, in the default (adaptive) mode, to
// q3d-demo.png; prints the path, the time per frame and the error against the double reference.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "render_setup.hpp"
#include "image/metrics.hpp"

namespace q3d::sim {

namespace {

// The median of a few timed frames: one frame alone is at the mercy of the first-touch page faults.
constexpr int timed_frames = 5;

} // namespace

int cmd_demo(int argc, char** argv) {
    arg_parser p("", "Render the teapot to q3d-demo.png and report the time per frame and the error against "
                     "the double-precision reference.");
    std::string out = "q3d-demo.png";
    render_request req;
    p.string_option("--output", "FILE.png", "where to write the PNG", &out, 'o');
    p.size_option("--size", "image size in pixels", &req.width, &req.height, max_image_side);
    p.epilog("Other commands: see 'q3d-sim --help'.");
    if (auto stop = p.parse(argc, argv)) return *stop;

    host_mesh mesh;
    std::string err;
    if (!load_request_mesh(req, mesh, err)) return fail(err);
    const render_options opt = to_render_options(req, mesh);

    image_rgb img;
    std::vector<double> ms;
    for (int i = 0; i < timed_frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        if (!render(mesh, opt, img, err)) return fail(err);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    if (!write_png(out, img, err)) return fail(err);

    render_options ref_opt = opt;
    ref_opt.reference = true;
    image_rgb ref;
    if (!render(mesh, ref_opt, ref, err)) return fail("reference: " + err);
    const image_error e = compare(img, ref);
    if (!p.quiet()) {
        std::printf("wrote %s (%dx%d, teapot, %u triangles, adaptive shading, budget %g LSB)\n", out.c_str(),
                    opt.width, opt.height, unsigned(mesh.indices.size() / 3), opt.budget_lsb);
        std::printf("time per frame: %.2f ms (median of %d, host build)\n", ms[ms.size() / 2], timed_frames);
        if (std::isinf(e.psnr_db))
            std::printf("error vs reference: identical\n");
        else
            std::printf("error vs reference: PSNR %.2f dB, max %d LSB, mean %.3f LSB, %.2f %% of pixels off by > 1 LSB\n",
                        e.psnr_db, e.max_abs, e.mean_abs, e.pct_pixels_over_1lsb);
    }
    return 0;
}

} // namespace q3d::sim
