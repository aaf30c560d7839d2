// host_sim/render/scene_setup.cpp - see scene_setup.hpp.
#include "render/scene_setup.hpp"

#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"

namespace q3d::sim {

namespace {
q16_16 q(int num, int den) { return q16_16::ratio(num, den); }

struct light_fill {
    vec3_16 vector;
    rgb8 color;
};

// The built-in scenes' camera (today's framing: their goldens depend on it).
bool fixed_camera(const q3d::mesh& m, const scene_params& p, mat4& model, mat4& view, mat4& proj, std::string& err) {
    const vec3_16 eye{q(0, 1), q(0, 1), q(31, 10)}, target{q(0, 1), q(0, 1), q(0, 1)}, up{q(0, 1), q(1, 1), q(0, 1)};
    if (look_at(eye, target, up, view) != status::ok) {
        err = "camera setup failed";
        return false;
    }
    if (perspective(degrees(40), q(p.width, p.height), q(1, 2), q(10, 1), proj) != status::ok) {
        err = "projection setup failed";
        return false;
    }
    // Undo the mesh's scale so the fitted [-1, 1] positions are the unit-size model.
    const q16_16 unfit = m.scale.raw() > 0 ? q16_16::ratio(65536, m.scale.raw()) : q16_16::one();
    model = rotation_y(p.turn) * scale_matrix(unfit);
    return true;
}

} // namespace

bool make_scene_setup(const host_mesh& hm, const scene_params& p, scene_setup& s, std::string& err) {
    s.mesh = hm.view();
    s.lights = shade::light_set<scene_max_lights>{};
    if (p.width <= 0 || p.height <= 0) {
        err = "bad frame size";
        return false;
    }
    if (p.fill_lights < 0 || p.fill_lights > max_fill_lights) {
        err = "fill lights must be 0.." + std::to_string(max_fill_lights);
        return false;
    }
    q16_16 light_z = q(-8, 5);  // view space: 1.5 units in front of the model centre
    if (p.camera.framed) {
        framed_view fv;  // lib/'s fit: reads the q2_14 positions only, so units do not matter
        if (!frame_view(s.mesh, p.camera, p.turn, p.turn_axis, p.width, p.height, fv, err)) return false;
        s.st = shade::rigid_shade_transform(fv.xf, 12);
        light_z = q16_16::from_raw(static_cast<std::int32_t>((1.5 - fv.eye_distance) * 65536.0));
    } else {
        mat4 model{}, view{}, proj{};
        if (!fixed_camera(s.mesh, p, model, view, proj, err)) return false;
        s.st = shade::rigid_shade_transform(make_transform(s.mesh, model, view, proj), 12);
    }

    shade::light dir{};
    dir.kind = shade::light_kind::directional;
    dir.vector = {q(-1, 1), q(1, 1), q(1, 1)};
    dir.color = {210, 210, 200};
    s.lights.add(dir);
    // Fill lights, dimmer: a cool one from the right and a warm bounce from below.
    const light_fill fills[max_fill_lights] = {{{q(1, 1), q(1, 4), q(1, 1)}, {70, 80, 110}},
                                               {{q(-1, 4), q(-1, 1), q(3, 4)}, {60, 50, 40}}};
    for (int i = 0; i < p.fill_lights && i < max_fill_lights; ++i) {
        shade::light f{};
        f.kind = shade::light_kind::directional;
        f.vector = fills[i].vector;
        f.color = fills[i].color;
        s.lights.add(f);
    }
    if (p.point_light) {
        shade::light pt{};
        pt.kind = shade::light_kind::point;
        pt.vector = {q(3, 2), q(1, 1), light_z};  // view space: up right, in front of the mesh
        pt.color = {170, 150, 120};
        s.lights.add(pt);
    }
    s.lights.ambient = {255, 255, 255};
    s.lights.two_sided = p.two_sided;
    s.lights.viewer = p.local_viewer ? shade::viewer_kind::local : shade::viewer_kind::infinite;
    s.mat.ambient = {28, 24, 22};
    s.mat.diffuse = {200, 130, 96};
    s.mat.specular = {170, 170, 170};
    s.mat.shininess = p.shininess;
    if (shade::prepare(s.lights, s.mat, s.st.position_frac_bits, s.lt) != status::ok) {
        err = "shininess must be 1.." + std::to_string(shade::max_shininess);
        return false;
    }
    s.cfg.width = p.width;
    s.cfg.height = p.height;
    s.cfg.raster.sub_bits = 4;
    s.cfg.raster.clip = rect{0, 0, p.width, p.height};
    s.cfg.raster.cull = p.cull_back ? cull_mode::back : cull_mode::none;
    const int bits = shade::recommended_specular_bits(p.shininess);
    s.spec_storage.assign(shade::specular_table::entries_for(bits), 0);
    if (shade::prepare_specular(s.spec, s.spec_storage.data(), s.spec_storage.size(), bits, p.shininess) !=
        status::ok) {
        err = "specular table setup failed";
        return false;
    }
    return true;
}

} // namespace q3d::sim
