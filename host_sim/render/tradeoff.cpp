// host_sim/render/tradeoff.cpp - see tradeoff.hpp.
#include "render/tradeoff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <ctime>

#include "q3d/depth.hpp"

namespace q3d::sim {

std::vector<tradeoff_mode> tradeoff_modes() {
    std::vector<tradeoff_mode> v;
    auto add = [&](std::string label, std::string name, shading_mode sm, int k, double budget) {
        tradeoff_mode m;
        m.label = std::move(label);
        m.name = std::move(name);
        m.params.mode = sm;
        m.params.k = k < 0 ? 0 : k;
        m.params.budget_q8 = budget < 0 ? 0u : static_cast<std::uint32_t>(budget * 256.0 + 0.5);
        m.k = k;
        m.budget = budget;
        v.push_back(m);
    };
    add("f", "flat", shading_mode::flat, -1, -1);
    add("g", "gouraud", shading_mode::gouraud, -1, -1);
    add("p", "phong", shading_mode::phong, -1, -1);
    for (int k = 1; k <= 6; ++k) add("c" + std::to_string(k), "combined", shading_mode::combined, k, -1);
    for (double b : {0.5, 1.0, 2.0, 4.0, 8.0}) {
        char l[16];
        std::snprintf(l, sizeof l, "a%g", b);
        add(l, "adaptive", shading_mode::adaptive, -1, b);
    }
    for (int k = 1; k <= 6; ++k) add("r" + std::to_string(k), "rows_combined", shading_mode::rows_combined, k, -1);
    return v;
}

bool mode_serves(const tradeoff_mode& m, const scene_setup& s) {
    return m.params.mode != shading_mode::rows_combined || !shade::needs_position(s.lt.features);
}

bool measure_mode(const scene_setup& s, const tradeoff_mode& m, int frames, const image_rgb& reference,
                  tradeoff_row& out, std::string& err) {
    const int w = s.cfg.width, h = s.cfg.height;
    std::vector<rgb888> px(std::size_t(w) * std::size_t(h));
    std::vector<std::uint16_t> z(px.size());
    framebuffer<rgb888> fb(px.data(), w, h);
    depth_buffer depth(z.data(), w, h);
    vertex_caches vc(s.mesh.vertex_count);
    // CPU time of this thread, not wall time: the figures then hold on a loaded machine too.
    auto now_ms = [] {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
    };
    std::vector<double> times;
    for (int f = 0; f < (frames < 1 ? 1 : frames); ++f) {
        const double t0 = now_ms();
        for (int y = 0; y < h; ++y) fb.fill_span(0, y, w, rgb888{0, 0, 0});
        depth.clear();
        const status st = draw_mode(s, s.cfg, m.params, fb, &depth, vc);
        const double t1 = now_ms();
        if (st != status::ok) {
            err = std::string("tradeoff: ") + m.label + ": " + to_string(st);
            return false;
        }
        times.push_back(t1 - t0);
    }
    std::sort(times.begin(), times.end());
    out.ms_per_frame = times[times.size() / 2];
    out.mode = m;
    out.image = image_rgb(w, h);
    for (std::size_t i = 0; i < px.size(); ++i) out.image.pixels[i] = px[i].to_rgb8();
    out.err = compare(out.image, reference);
    return true;
}

const char* tradeoff_csv_header() {
    return "scene,mode,k,budget_lsb,ms_per_frame,psnr_db,max_err_lsb,mean_err_lsb,pct_pixels_over_1lsb";
}

std::string tradeoff_csv_line(const tradeoff_row& r) {
    char k[16] = "", b[16] = "", rest[160];
    if (r.mode.k >= 0) std::snprintf(k, sizeof k, "%d", r.mode.k);
    if (r.mode.budget >= 0) std::snprintf(b, sizeof b, "%g", r.mode.budget);
    const double psnr = std::isinf(r.err.psnr_db) ? 999.0 : r.err.psnr_db;
    std::snprintf(rest, sizeof rest, "%.4f,%.2f,%d,%.4f,%.3f", r.ms_per_frame, psnr, r.err.max_abs, r.err.mean_abs,
                  r.err.pct_pixels_over_1lsb);
    return r.scene + "," + r.mode.name + "," + k + "," + b + "," + rest;
}

} // namespace q3d::sim
