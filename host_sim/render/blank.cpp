// host_sim/render/blank.cpp - see blank.hpp.
#include "render/blank.hpp"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "q3d/geometry/transform.hpp"
#include "render/draw_modes.hpp"

namespace q3d::sim {

namespace {

struct clip_corner {
    double x, y, z, w;
};

bool degenerate_in_mesh(const host_mesh& m, const std::uint16_t* t) {
    const std::int16_t* a = &m.positions[std::size_t(t[0]) * 3];
    const std::int16_t* b = &m.positions[std::size_t(t[1]) * 3];
    const std::int16_t* c = &m.positions[std::size_t(t[2]) * 3];
    const std::int64_t u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 && u[0] * v[1] - u[1] * v[0] == 0;
}

// All three corners beyond one plane of the view volume (clip space: -w <= x, y <= w, 0 <= z <= w).
bool outside_view(const clip_corner* c) {
    auto all = [&](auto beyond) { return beyond(c[0]) && beyond(c[1]) && beyond(c[2]); };
    return all([](const clip_corner& p) { return p.w <= 0; }) || all([](const clip_corner& p) { return p.z < 0; }) ||
           all([](const clip_corner& p) { return p.z > p.w; }) || all([](const clip_corner& p) { return p.x < -p.w; }) ||
           all([](const clip_corner& p) { return p.x > p.w; }) || all([](const clip_corner& p) { return p.y < -p.w; }) ||
           all([](const clip_corner& p) { return p.y > p.w; });
}

void classify(const host_mesh& m, const scene_setup& s, const std::uint16_t* t, frame_census& c) {
    if (degenerate_in_mesh(m, t)) {
        ++c.degenerate;
        return;
    }
    clip_corner p[3];
    for (int i = 0; i < 3; ++i) {
        const vec4_16 v = transform_point(s.st.xf.mvp, &m.positions[std::size_t(t[i]) * 3]);
        p[i] = {v.x.raw() / 65536.0, v.y.raw() / 65536.0, v.z.raw() / 65536.0, v.w.raw() / 65536.0};
    }
    if (outside_view(p)) {
        ++c.outside;
        return;
    }
    if (p[0].w <= 0 || p[1].w <= 0 || p[2].w <= 0) {  // crosses the eye plane: clipped, some of it shows
        ++c.visible;
        return;
    }
    // Signed area in pixels, y up: positive for a counter-clockwise (front) face.
    const double hw = s.cfg.width / 2.0, hh = s.cfg.height / 2.0;
    double sx[3], sy[3];
    for (int i = 0; i < 3; ++i) {
        sx[i] = p[i].x / p[i].w * hw;
        sy[i] = p[i].y / p[i].w * hh;
    }
    const double area = ((sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0])) / 2;
    double longest = 0;  // the longest edge, pixels
    for (int i = 0; i < 3; ++i)
        longest = std::fmax(longest, std::hypot(sx[(i + 1) % 3] - sx[i], sy[(i + 1) % 3] - sy[i]));
    // Smaller than a pixel first: a far model's triangles have almost no area whatever their angle.
    if (longest < 1) ++c.tiny;
    else if (const double across = 2 * std::fabs(area) / longest; across < 2 && across * 8 < longest)
        ++c.edge_on;  // a sliver: under 2 pixels across and 8 times longer than wide, so (nearly) edge-on
    else if (area < 0 && s.cfg.raster.cull == cull_mode::back) ++c.culled;
    else if (std::fabs(area) < 0.5) ++c.tiny;
    else ++c.visible;
}

void add_part(std::string& s, std::size_t n, const char* what) {
    if (n == 0) return;
    s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
}

} // namespace

bool census_of(const host_mesh& mesh, const render_options& opt, frame_census& out, std::string& err) {
    scene_setup s;
    if (!make_scene_setup(mesh, scene_params_of(opt), s, err)) return false;
    out = frame_census{};
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        ++out.triangles;
        classify(mesh, s, &mesh.indices[i], out);
    }
    return true;
}

std::size_t drawn_pixels(const image_rgb& img) {
    std::size_t n = 0;
    for (const rgb8& p : img.pixels) n += (p.r | p.g | p.b) != 0;
    return n;
}

bool looks_blank(std::size_t drawn, std::size_t total) { return drawn <= 4 && drawn * 10000 <= total; }

namespace {

const char* const try_culled = "--cull none or --cull auto (faces wound clockwise?)";
const char* const try_tiny = "a larger --size or a smaller --distance";
const char* const try_edge_on = "another view, e.g. --yaw 35 --pitch 30 (a planar mesh seen edge-on)";
const char* const try_outside = "--distance 0 (frame the bounding sphere) or other --yaw/--pitch";

// The triangles' classes, "of N triangles, 3 culled, ...".
std::string census_parts(const frame_census& c) {
    std::string parts;
    add_part(parts, c.culled, "back faces culled");
    add_part(parts, c.outside, "outside the view");
    add_part(parts, c.tiny, "smaller than a pixel");
    add_part(parts, c.edge_on, "seen edge-on");
    add_part(parts, c.degenerate, "degenerate (collinear corners)");
    add_part(parts, c.visible, "facing the camera");
    return "of " + std::to_string(c.triangles) + " triangles, " + (parts.empty() ? "none" : parts);
}

// A blank frame: what to try for every class that took triangles.
std::string blank_tries(const frame_census& c) {
    std::string tries;
    if (c.culled) tries += std::string("; ") + try_culled;
    if (c.tiny) tries += std::string("; ") + try_tiny;
    if (c.edge_on) tries += std::string("; ") + try_edge_on;
    if (c.outside) tries += std::string("; ") + try_outside;
    if (c.degenerate == c.triangles) tries += "; the file has no triangle with area: check it in a modeller";
    return tries.empty() ? "" : "; try" + tries.substr(1);
}

// An almost empty frame draws something, so back faces are culled as usual: what to try for the
// largest of the classes that shrink the picture.
std::string sparse_tries(const frame_census& c) {
    const std::pair<std::size_t, const char*> causes[] = {
        {c.tiny, try_tiny}, {c.edge_on, try_edge_on}, {c.outside, try_outside}};
    const auto* most = &causes[0];
    for (const auto& k : causes)
        if (k.first > most->first) most = &k;
    return most->first == 0 ? "" : std::string("; try ") + most->second;
}

} // namespace

std::string blank_message(const std::string& what, std::size_t drawn, const frame_census& c) {
    return what + ": the frame is blank (" + std::to_string(drawn) + " pixels drawn): " + census_parts(c) + blank_tries(c);
}

bool looks_sparse(std::size_t drawn, std::size_t total) { return drawn * 100 < total; }

std::string sparse_message(const std::string& what, std::size_t drawn, std::size_t total, const frame_census& c) {
    char share[32];
    std::snprintf(share, sizeof share, "%.2g", 100.0 * double(drawn) / double(total ? total : 1));
    return what + ": the model covers " + std::to_string(drawn) + " of " + std::to_string(total) + " pixels (" + share +
           " %, under 1 %): " + census_parts(c) + sparse_tries(c);
}

std::string blank_warning(const std::string& what, const host_mesh& mesh, const render_options& opt,
                          const image_rgb& img) {
    const std::size_t drawn = drawn_pixels(img), total = img.pixels.size();
    const bool blank = looks_blank(drawn, total);
    if (!blank && !looks_sparse(drawn, total)) return {};
    frame_census c;
    std::string err;
    if (!census_of(mesh, opt, c, err))
        return what + ": the frame is " + (blank ? "blank" : "almost empty") + " (" + std::to_string(drawn) +
               " pixels drawn); " + err;
    return blank ? blank_message(what, drawn, c) : sparse_message(what, drawn, total, c);
}

} // namespace q3d::sim
