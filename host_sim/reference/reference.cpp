// host_sim/reference/reference.cpp - see reference.hpp.
#include "reference/reference.hpp"

#include <cmath>
#include <cstdint>

#include "q3d/depth.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::sim {

namespace {

using vec = std::array<double, 3>;

double dot(const vec& a, const vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

vec unit(vec a) {
    const double l = std::sqrt(dot(a, a));
    if (l == 0.0) return {0.0, 0.0, 1.0};
    return {a[0] / l, a[1] / l, a[2] / l};
}

double from_q16(q16_16 v) { return v.raw() / 65536.0; }

// The reference span shader: the lighting in double at each pixel that passes the depth test.
class reference_shader {
public:
    reference_shader(const ref_lighting& rl, int position_frac_bits, image_rgb& img, depth_buffer& depth)
        : rl_(&rl), pos_scale_(1.0 / (65536.0 * double(1 << position_frac_bits))), img_(&img), depth_(&depth) {}

    template <int NV>
    void operator()(const span<NV>& s) {
        static_assert(NV == 6, "the reference reads normals and positions");
        std::uint16_t* zrow = depth_->row(s.y);
        std::uint32_t z = s.z;
        for (int x = s.x0; x < s.x1; ++x, z += static_cast<std::uint32_t>(s.dz)) {
            const std::uint16_t zz = static_cast<std::uint16_t>(z >> 16);
            if (!(zz < zrow[x])) continue;
            zrow[x] = zz;
            const std::uint32_t i = static_cast<std::uint32_t>(x - s.x0);
            double v[6];
            for (int c = 0; c < 6; ++c)  // the same modular value lib/ walks to
                v[c] = static_cast<std::int32_t>(static_cast<std::uint32_t>(s.v[c]) + static_cast<std::uint32_t>(s.dv[c]) * i);
            const vec n{v[0], v[1], v[2]};
            const vec p{v[3] * pos_scale_, v[4] * pos_scale_, v[5] * pos_scale_};
            const vec I = ref_light_at(*rl_, n, p);
            auto ch = [](double c) {
                const double k = c < 0.0 ? 0.0 : (c > 255.0 ? 255.0 : c);
                return static_cast<std::uint8_t>(std::floor(k + 0.5));
            };
            img_->at(x, s.y) = rgb8{ch(I[0]), ch(I[1]), ch(I[2])};
        }
    }

private:
    const ref_lighting* rl_;
    double pos_scale_;
    image_rgb* img_;
    depth_buffer* depth_;
};

} // namespace

ref_lighting make_ref_lighting(const shade::light_set<scene_max_lights>& ls, const shade::material& m) {
    ref_lighting r;
    const double ma[3] = {double(m.ambient.r), double(m.ambient.g), double(m.ambient.b)};
    const double md[3] = {double(m.diffuse.r), double(m.diffuse.g), double(m.diffuse.b)};
    const double ms[3] = {double(m.specular.r), double(m.specular.g), double(m.specular.b)};
    const double la[3] = {double(ls.ambient.r), double(ls.ambient.g), double(ls.ambient.b)};
    for (int c = 0; c < 3; ++c) r.ambient[c] = ma[c] * la[c] / 255.0;
    for (int i = 0; i < ls.count; ++i) {
        const shade::light& l = ls.lights[i];
        ref_light o;
        o.point = l.kind == shade::light_kind::point;
        const vec v{from_q16(l.vector.x), from_q16(l.vector.y), from_q16(l.vector.z)};
        o.v = o.point ? v : unit(v);
        const double lc[3] = {double(l.color.r), double(l.color.g), double(l.color.b)};
        for (int c = 0; c < 3; ++c) {
            o.kd[c] = md[c] * lc[c] / 255.0;
            o.ks[c] = ms[c] * lc[c] / 255.0;
        }
        r.lights.push_back(o);
    }
    r.shininess = m.shininess;
    r.local_viewer = ls.viewer == shade::viewer_kind::local;
    r.two_sided = ls.two_sided;
    return r;
}

std::array<double, 3> ref_light_at(const ref_lighting& rl, vec n, vec p) {
    n = unit(n);
    const vec v = rl.local_viewer ? unit({-p[0], -p[1], -p[2]}) : vec{0.0, 0.0, 1.0};
    if (rl.two_sided && dot(n, v) < 0.0) n = {-n[0], -n[1], -n[2]};
    vec I = rl.ambient;
    for (const ref_light& l : rl.lights) {
        const vec L = l.point ? unit({l.v[0] - p[0], l.v[1] - p[1], l.v[2] - p[2]}) : l.v;
        const vec H = unit({L[0] + v[0], L[1] + v[1], L[2] + v[2]});
        const double ndl = dot(n, L);
        const double d = ndl > 0.0 ? ndl : 0.0;
        const double ndh = dot(n, H);
        const double gate = ndl <= 0.0 ? 0.0 : (ndl < 1.0 / 16.0 ? 16.0 * ndl : 1.0);  // evaluate.hpp's ramp
        const double s = ndh > 0.0 ? gate * std::pow(ndh, double(rl.shininess)) : 0.0;
        for (int c = 0; c < 3; ++c) I[c] += l.kd[c] * d + l.ks[c] * s;
    }
    return I;
}

bool render_reference(const scene_setup& s, image_rgb& out, std::string& err) {
    const int w = s.cfg.width, h = s.cfg.height;
    out = image_rgb(w, h, rgb8{0, 0, 0});
    std::vector<std::uint16_t> zbuf(std::size_t(w) * std::size_t(h), 0xFFFF);
    depth_buffer depth(zbuf.data(), w, h);
    const ref_lighting rl = make_ref_lighting(s.lights, s.mat);
    reference_shader shader(rl, s.st.position_frac_bits, out, depth);
    constexpr unsigned all = shade::all_features;
    std::vector<clip_vertex<6>> cache(s.mesh.vertex_count);
    const status st = draw_indexed<6>(s.mesh, s.cfg, shade::smooth_vertex<all>{&s.mesh, &s.st}, accept_all{}, shader,
                                      cache.data());
    if (st != status::ok) {
        err = std::string("reference render: ") + to_string(st);
        return false;
    }
    return true;
}

} // namespace q3d::sim
