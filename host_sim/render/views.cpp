// host_sim/render/views.cpp - see views.hpp.
#include "render/views.hpp"

#include <cstdint>
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/writer.hpp"
#include "q3d/shade/select.hpp"

namespace q3d::sim {

namespace {

// A target that counts what is written to each pixel.
struct count_target {
    using pixel_type = gray8;
    image_gray* img;
    rect bounds() const { return {0, 0, img->width, img->height}; }
    void bump(int x, int y, int n) {
        for (int i = 0; i < n; ++i) {
            std::uint8_t& c = img->at(x + i, y);
            c = static_cast<std::uint8_t>(c == 255 ? 255 : c + 1);
        }
    }
    void write_span(int x, int y, int n, const gray8*) { bump(x, y, n); }
    void fill_span(int x, int y, int n, gray8) { bump(x, y, n); }
};
static_assert(is_target_v<count_target>);

// Span shader of the normals view (NV >= 3: the smooth varyings).
struct normals_shader {
    framebuffer<rgb888>* fb;
    depth_buffer* depth;
    template <int NV>
    void operator()(const span<NV>& s) const {
        shade::depth_cursor<depth_buffer> z(depth, s);
        std::uint32_t v[3] = {std::uint32_t(s.v[0]), std::uint32_t(s.v[1]), std::uint32_t(s.v[2])};
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) {
                const vec3_n n = shade::detail::unit_of(std::int32_t(v[0]), std::int32_t(v[1]), std::int32_t(v[2]));
                auto ch = [](q2_14 c) { return static_cast<unsigned>((std::int32_t(c.raw()) + 16384) * 255 / 32768); };
                fb->at(x, s.y) = rgb888::from_rgb8(ch(n.x), ch(n.y), ch(n.z));
            }
            for (int i = 0; i < 3; ++i) v[i] += std::uint32_t(s.dv[i]);
        }
    }
};

bool ok_or(status st, const char* what, std::string& err) {
    if (st == status::ok) return true;
    err = std::string(what) + ": " + to_string(st);
    return false;
}

// The flat kernel for views that show coverage or depth only; it must still hold the features the
// scene's lighting needs (shade/draw_checks.hpp), so pick them once per draw.
template <class Target>
status coverage_draw(const scene_setup& s, Target& t, depth_buffer& depth) {
    return shade::with_features(s.lt.features, [&](auto f) {
        return shade::draw_flat<decltype(f)::value>(s.mesh, s.st, s.cfg, s.lt, s.spec, t, &depth);
    });
}

} // namespace

image_rgb gray_to_rgb(const image_gray& g) {
    image_rgb out(g.width, g.height);
    for (std::size_t i = 0; i < g.pixels.size(); ++i) out.pixels[i] = rgb8{g.pixels[i], g.pixels[i], g.pixels[i]};
    return out;
}

bool render_overdraw_view(const scene_setup& s, image_gray& out, std::string& err) {
    out = image_gray(s.cfg.width, s.cfg.height, 0);
    std::vector<std::uint16_t> z(out.pixels.size(), 0xFFFF);
    depth_buffer depth(z.data(), out.width, out.height);
    count_target t{&out};
    return ok_or(coverage_draw(s, t, depth), "overdraw view", err);
}

bool render_depth_view(const scene_setup& s, image_gray& out, std::string& err) {
    const int w = s.cfg.width, h = s.cfg.height;
    std::vector<std::uint16_t> z(std::size_t(w) * std::size_t(h), 0xFFFF);
    depth_buffer depth(z.data(), w, h);
    std::vector<gray8> px(z.size());
    framebuffer<gray8> fb(px.data(), w, h);
    if (!ok_or(coverage_draw(s, fb, depth), "depth view", err)) return false;
    out = image_gray(w, h, 0);
    for (std::size_t i = 0; i < z.size(); ++i)
        out.pixels[i] = z[i] == 0xFFFF ? 0 : static_cast<std::uint8_t>(255 - (z[i] >> 8) + (z[i] >> 8 == 255 ? 1 : 0));
    return true;
}

bool render_normals_view(const scene_setup& s, image_rgb& out, std::string& err) {
    const int w = s.cfg.width, h = s.cfg.height;
    std::vector<std::uint16_t> z(std::size_t(w) * std::size_t(h), 0xFFFF);
    depth_buffer depth(z.data(), w, h);
    std::vector<rgb888> px(z.size(), rgb888{0, 0, 0});
    framebuffer<rgb888> fb(px.data(), w, h);
    normals_shader sh{&fb, &depth};
    if (!ok_or(draw_indexed<3>(s.mesh, s.cfg, shade::smooth_vertex<0>{&s.mesh, &s.st}, accept_all{}, sh),
               "normals view", err))
        return false;
    out = image_rgb(w, h);
    for (std::size_t i = 0; i < px.size(); ++i) out.pixels[i] = px[i].to_rgb8();
    return true;
}

} // namespace q3d::sim
