// apps/q3d-sim/cmd_tradeoff.cpp - q3d-sim tradeoff: every scene in every shading mode, timed and
// compared with the double reference; tradeoff.csv, tradeoff.png and heat maps into --out-dir.
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "render_setup.hpp"
#include "reference/reference.hpp"
#include "render/plot.hpp"
#include "render/tradeoff.hpp"
#include "scenes/scenes.hpp"

namespace q3d::sim {

namespace {

const char* examples =
    "Writes DIR/tradeoff.csv (scene,mode,k,budget_lsb,ms_per_frame,psnr_db,max_err_lsb,mean_err_lsb,\n"
    "pct_pixels_over_1lsb), DIR/tradeoff.png (PSNR against frame time, means over the scenes) and\n"
    "DIR/heat-SCENE-MODE.png (error heat maps of the first scene). Time figures need a Release build.\n"
    "examples:\n"
    "  q3d-sim tradeoff --out-dir out\n"
    "  q3d-sim tradeoff --scenes sphere,teapot --frames 5 --shininess 128 --out-dir out128\n"
    "  q3d-sim tradeoff --no-point-light --out-dir out-dir   (one directional light, no point light)\n";

std::vector<std::string> split_commas(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

bool make_dir(const std::string& d, std::string& err) {
    if (mkdir(d.c_str(), 0777) == 0 || errno == EEXIST) return true;
    err = d + ": " + std::strerror(errno);
    return false;
}

bool write_csv(const std::string& path, const std::vector<tradeoff_row>& rows, std::string& err) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
        err = path + ": " + std::strerror(errno);
        return false;
    }
    std::fprintf(f, "%s\n", tradeoff_csv_header());
    for (const tradeoff_row& r : rows) std::fprintf(f, "%s\n", tradeoff_csv_line(r).c_str());
    if (std::fclose(f) != 0) {
        err = path + ": write failed";
        return false;
    }
    return true;
}

// One point per mode: mean frame time and mean PSNR (identical images count as 99 dB) over the scenes.
std::vector<plot_point> mode_points(const std::vector<tradeoff_row>& rows) {
    std::vector<plot_point> pts;
    std::map<std::string, std::size_t> index;
    std::vector<int> counts;
    for (const tradeoff_row& r : rows) {
        auto it = index.find(r.mode.label);
        if (it == index.end()) {
            it = index.emplace(r.mode.label, pts.size()).first;
            pts.push_back(plot_point{0.0, 0.0, r.mode.label});
            counts.push_back(0);
        }
        plot_point& p = pts[it->second];
        p.x += r.ms_per_frame;
        p.y += std::isinf(r.err.psnr_db) ? 99.0 : std::min(r.err.psnr_db, 99.0);
        ++counts[it->second];
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
        pts[i].x /= counts[i];
        pts[i].y /= counts[i];
    }
    return pts;
}

} // namespace

int cmd_tradeoff(int argc, char** argv) {
    arg_parser p("tradeoff", "Time every shading mode on the standard scenes and compare each with the double reference.");
    std::string out_dir = "tradeoff-out", scenes_arg = "sphere,torus,teapot,bunny";
    int frames = 20, shininess = 32, width = 240, height = 240;
    p.string_option("--out-dir", "DIR", "where the csv, the plot and the heat maps go", &out_dir);
    p.string_option("--scenes", "A,B,..", "scenes to measure (the first also gets heat maps)", &scenes_arg);
    p.int_option("--frames", "N", "frames timed per mode (the median is reported)", &frames, 1, 100000);
    p.int_option("--shininess", "N", "the material's shininess", &shininess, 1, 1024);
    p.size_option("--size", "image size in pixels (the rasterizer's limit: see q3d-sim render --help)", &width,
                  &height, max_image_side);
    int fill_lights = 0;
    bool no_point_light = false;
    p.int_option("--fill-lights", "N", "more directional lights (0..2, as q3d-sim render's)", &fill_lights, 0,
                 max_fill_lights);
    p.flag("--no-point-light", "drop the scenes' point light (directional lights only)", &no_point_light);
    p.epilog(examples);
    if (auto stop = p.parse(argc, argv)) return *stop;
    const std::vector<std::string> scenes = split_commas(scenes_arg);
    if (scenes.empty()) return p.usage_error("--scenes: no scene named");
    for (const std::string& s : scenes) {
        bool known = false;
        for (const std::string& n : scene_names()) known = known || n == s;
        if (!known) return p.usage_error("--scenes: unknown scene '" + s + "'");
    }
    std::string err;
    if (!make_dir(out_dir, err)) return fail(err);

    const std::vector<tradeoff_mode> modes = tradeoff_modes();
    std::vector<tradeoff_row> rows;
    progress_line progress("tradeoff", int(scenes.size() * modes.size()), p.quiet());
    int done = 0;
    for (std::size_t si = 0; si < scenes.size(); ++si) {
        host_mesh mesh;
        if (!make_scene_mesh(scenes[si], 1, mesh, err)) return fail(err);
        scene_params sp;
        sp.shininess = shininess;
        sp.width = width;
        sp.height = height;
        sp.fill_lights = fill_lights;
        sp.point_light = !no_point_light;
        scene_setup setup;
        if (!make_scene_setup(mesh, sp, setup, err)) return fail(err);
        image_rgb reference;
        if (!render_reference(setup, reference, err)) return fail(err);
        for (const tradeoff_mode& m : modes) {
            if (!mode_serves(m, setup)) {
                progress.step(++done);
                continue;
            }
            tradeoff_row row;
            row.scene = scenes[si];
            if (!measure_mode(setup, m, frames, reference, row, err)) return fail(err);
            if (si == 0) {
                const std::string path = out_dir + "/heat-" + scenes[si] + "-" + m.label + ".png";
                if (!write_png(path, heatmap(row.image, reference), err)) return fail(err);
            }
            row.image = image_rgb();
            rows.push_back(row);
            progress.step(++done);
        }
    }
    progress.finish();
    if (!write_csv(out_dir + "/tradeoff.csv", rows, err)) return fail(err);
    const image_rgb plot = scatter_plot(mode_points(rows), "q3d shading: accuracy vs time",
                                        "ms per frame (mean over scenes)", "PSNR dB vs double reference");
    if (!write_png(out_dir + "/tradeoff.png", plot, err)) return fail(err);
    if (!p.quiet()) {
        std::printf("%-8s %-9s %2s %6s %9s %8s %4s %8s %7s\n", "scene", "mode", "k", "budget", "ms/frame", "PSNR", "max",
                    "mean", ">1LSB%");
        for (const tradeoff_row& r : rows)
            std::printf("%-8s %-9s %2s %6s %9.3f %8.2f %4d %8.4f %7.3f\n", r.scene.c_str(), r.mode.name.c_str(),
                        r.mode.k >= 0 ? std::to_string(r.mode.k).c_str() : "",
                        r.mode.budget >= 0 ? (std::ostringstream() << r.mode.budget).str().c_str() : "",
                        r.ms_per_frame, r.err.psnr_db, r.err.max_abs, r.err.mean_abs, r.err.pct_pixels_over_1lsb);
        std::printf("wrote %s/tradeoff.csv, %s/tradeoff.png, %s/heat-%s-*.png\n", out_dir.c_str(), out_dir.c_str(),
                    out_dir.c_str(), scenes[0].c_str());
    }
    return 0;
}

} // namespace q3d::sim
