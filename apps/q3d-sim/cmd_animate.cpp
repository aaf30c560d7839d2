// apps/q3d-sim/cmd_animate.cpp - q3d-sim animate: a turntable of N frames as numbered PNGs plus a
// contact sheet of all frames.
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "contact_sheet.hpp"
#include "png_out.hpp"
#include "render_setup.hpp"
#include "render/blank.hpp"

namespace q3d::sim {

namespace {

std::string frame_path(const std::string& prefix, int i) {
    char num[16];
    std::snprintf(num, sizeof num, "%03d", i);
    return prefix + "-" + num + ".png";
}

} // namespace

int cmd_animate(int argc, char** argv) {
    arg_parser p("animate", "Render a turntable: N frames turning the model once about an axis (--axis), "
                            "written as PREFIX-000.png ... and a contact sheet PREFIX-sheet.png.");
    render_request req;
    int frames = 24;
    std::string prefix;
    add_render_options(p, req, true);
    p.choice_option("--axis", {"x", "y", "z"}, "the model axis the turntable turns about", &req.axis);
    p.int_option("--frames", "N", "number of frames in one turn", &frames, 1, 3600);
    p.string_option("--output", "PREFIX", "path prefix of the frames (default: SCENE)", &prefix, 'o');
    p.epilog("example:\n  q3d-sim animate --scene bunny --frames 36 -o out/bunny\n");
    if (auto stop = p.parse(argc, argv)) return *stop;
    if (const int rc = check_render_request(p, req); rc >= 0) return rc;
    if (prefix.empty()) prefix = request_stem(req);

    host_mesh mesh;
    std::string err;
    if (!load_request_mesh(req, mesh, err)) return fail(err);
    render_options opt = to_render_options(req, mesh);
    const bool gray = is_gray_output(opt);

    contact_sheet sheet(frames, opt.width, opt.height);
    int blank_frames = 0;
    progress_line progress("animate", frames, p.quiet());
    for (int i = 0; i < frames; ++i) {
        // The binary angle of frame i: i/N of a turn, exact in 16 bits for N dividing 65536.
        opt.turn = static_cast<std::uint16_t>((std::uint32_t(i) * 65536u) / std::uint32_t(frames));
        image_rgb img;
        bool ok = false;
        if (opt.view == view_mode::overdraw) {
            image_gray counts;
            ok = render_overdraw(mesh, opt, counts, err);
            if (ok) {
                img = image_rgb(counts.width, counts.height);
                for (std::size_t j = 0; j < counts.pixels.size(); ++j)
                    img.pixels[j] = {counts.pixels[j], counts.pixels[j], counts.pixels[j]};
            }
        } else {
            ok = render(mesh, opt, img, err);
        }
        const std::string path = frame_path(prefix, i);
        if (!ok || !write_render_png(path, img, gray, err)) return fail(err);
        // Say why for the first blank frame, then count the others.
        if (looks_blank(drawn_pixels(img), img.pixels.size()) && blank_frames++ == 0) warn_blank(path, mesh, opt, img);
        sheet.place(i, img);
        progress.step(i + 1);
    }
    progress.finish();
    if (blank_frames > 1) warn(std::to_string(blank_frames) + " of " + std::to_string(frames) + " frames are blank");
    const std::string sheet_path = prefix + "-sheet.png";
    if (!write_png(sheet_path, sheet.image(), err)) return fail(err);
    if (!p.quiet())
        std::printf("wrote %d frames %s ... %s and the contact sheet %s\n", frames, frame_path(prefix, 0).c_str(),
                    frame_path(prefix, frames - 1).c_str(), sheet_path.c_str());
    return 0;
}

} // namespace q3d::sim
