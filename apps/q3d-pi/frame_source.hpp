// apps/q3d-pi/frame_source.hpp - what q3d-pi draws into each band: the turning scene (the
// simulator's scene set-up and draw calls, so the glass equals q3d-sim panel's) or the test pattern,
// plus the FPS overlay in q3d's own font.
#pragma once
#include <memory>
#include <string>

#include "q3d/depth.hpp"
#include "q3d/font.hpp"
#include "q3d/ports/test_pattern.hpp"
#include "q3d/target.hpp"
#include "render/draw_modes.hpp"
#include "render/scene_setup.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::pi {

struct options;

class frame_source {
public:
    // Loads the scene or mesh (unless --pattern). False + err ("FILE:LINE: what" for files).
    bool open(const options& o, int width, int height, std::string& err);
    // Set up frame f: the scene turned by 4 degrees per frame (as q3d-sim panel --frames does).
    bool prepare(int frame, std::string& err);
    // The overlay text for the frame being prepared (empty: none).
    void set_overlay(std::string text) { overlay_ = std::move(text); }

    template <class F>
    status draw(framebuffer<F>& band, depth_buffer* depth) {
        status s = status::ok;
        if (pattern_) {
            ports::draw_test_pattern(band, w_, h_, note_.empty() ? nullptr : note_.c_str());
        } else {
            const F black = F::from_rgb8(0, 0, 0);
            for (int y = band.bounds().y0; y < band.bounds().y1; ++y) band.fill_span(0, y, w_, black);
            draw_config cfg = setup_->cfg;
            cfg.raster.clip = band.bounds();
            s = sim::draw_mode(*setup_, cfg, mode_, band, depth, *caches_);
        }
        if (!overlay_.empty()) draw_text(band, 4, 4, overlay_.c_str(), F::from_rgb8(255, 255, 255), scale_);
        return s;
    }

private:
    bool pattern_ = false, numbered_ = false;
    int w_ = 0, h_ = 0, scale_ = 1;
    sim::host_mesh mesh_;
    sim::scene_params params_{};
    sim::mode_params mode_{};
    std::unique_ptr<sim::scene_setup> setup_;
    std::unique_ptr<sim::vertex_caches> caches_;
    std::string note_, overlay_;
};

} // namespace q3d::pi
