// apps/q3d-sim/cmd_diff.cpp - q3d-sim diff A.png B.png: PSNR, per-channel max/mean error, share of
// pixels off by more than 1 LSB, optionally a heat map. Exit 0 whenever both images could be compared.
#include <cmath>
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "image/metrics.hpp"

namespace q3d::sim {

int cmd_diff(int argc, char** argv) {
    arg_parser p("diff", "Compare two PNGs of the same size, in LSB of 8-bit channels.");
    std::string a_path, b_path, heat_path;
    p.positional("A.png", "the first image", &a_path);
    p.positional("B.png", "the second image", &b_path);
    p.string_option("--heatmap", "OUT.png",
                    "write the per-pixel max channel error as colours (black 0, blue 1, green 2-3, yellow 4, "
                    "orange 5-7, red >= 8 LSB)",
                    &heat_path);
    p.epilog("example:\n  q3d-sim diff q3d-demo.png reference.png --heatmap diff.png\n");
    if (auto stop = p.parse(argc, argv)) return *stop;

    image_rgb a, b;
    std::string err;
    if (!read_png(a_path, a, err) || !read_png(b_path, b, err)) return fail(err);
    if (a.width != b.width || a.height != b.height)
        return fail("the images differ in size: " + a_path + " is " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + ", " + b_path + " is " + std::to_string(b.width) + "x" +
                    std::to_string(b.height));
    const image_error e = compare(a, b);
    if (!heat_path.empty() && !write_png(heat_path, heatmap(a, b), err)) return fail(err);
    if (p.quiet()) return 0;
    std::printf("%s vs %s (%dx%d)\n", a_path.c_str(), b_path.c_str(), a.width, a.height);
    if (std::isinf(e.psnr_db))
        std::printf("PSNR: inf (identical)\n");
    else
        std::printf("PSNR: %.2f dB\n", e.psnr_db);
    std::printf("channel  max  mean\n");
    std::printf("red    %5d  %.4f\n", e.r.max_abs, e.r.mean_abs);
    std::printf("green  %5d  %.4f\n", e.g.max_abs, e.g.mean_abs);
    std::printf("blue   %5d  %.4f\n", e.b.max_abs, e.b.mean_abs);
    std::printf("all    %5d  %.4f\n", e.max_abs, e.mean_abs);
    std::printf("pixels off by more than 1 LSB: %.3f %%\n", e.pct_pixels_over_1lsb);
    if (!heat_path.empty()) std::printf("heat map: %s\n", heat_path.c_str());
    return 0;
}

} // namespace q3d::sim
