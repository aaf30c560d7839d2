// apps/q3d-pi/frame_source.cpp - see frame_source.hpp.
#include "frame_source.hpp"

#include <cstdio>
#include <vector>

#include "mesh_io/load.hpp"
#include "options.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

namespace q3d::pi {

bool frame_source::open(const options& o, int width, int height, std::string& err) {
    w_ = width;
    h_ = height;
    scale_ = width >= 200 ? 2 : 1;
    pattern_ = o.pattern;
    numbered_ = o.frames != 1;
    if (pattern_) return true;
    if (o.mesh.empty()) {
        if (!sim::make_scene_mesh(o.scene, 1, mesh_, err)) return false;
    } else {
        std::vector<std::string> warnings;
        if (!sim::load_mesh(o.mesh, mesh_, warnings, err)) return false;
        for (const std::string& w : warnings) std::fprintf(stderr, "q3d-pi: warning: %s\n", w.c_str());
    }
    // The options q3d-sim's render() derives from the same words (render/render.hpp).
    sim::render_options ro;
    for (int i = 0; i < sim::shading_mode_count; ++i)
        if (o.shading == sim::shading_mode_names[i]) ro.shading = static_cast<sim::shading_mode>(i);
    ro.k = o.k;
    ro.budget_lsb = o.budget;
    ro.width = width;
    ro.height = height;
    mode_ = sim::mode_params_of(ro);
    params_ = sim::scene_params_of(ro);
    return true;
}

bool frame_source::prepare(int frame, std::string& err) {
    if (pattern_) {
        note_ = numbered_ ? "frame " + std::to_string(frame + 1) : std::string();
        return true;
    }
    params_.turn = static_cast<std::uint16_t>((65536u / 90u) * unsigned(frame));  // 4 degrees per frame
    setup_ = std::make_unique<sim::scene_setup>();
    if (!sim::make_scene_setup(mesh_, params_, *setup_, err)) return false;
    if (!caches_) caches_ = std::make_unique<sim::vertex_caches>(setup_->mesh.vertex_count);
    return true;
}

} // namespace q3d::pi
