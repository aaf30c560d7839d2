// host_sim/render/plot.cpp - see plot.hpp.
#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/target.hpp"

namespace q3d::sim {

namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `n` ticks over `range`.
double nice_step(double range, int n) {
    const double raw = range / n;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

} // namespace

image_rgb scatter_plot(const std::vector<plot_point>& pts, const std::string& title, const std::string& x_label,
                       const std::string& y_label, int width, int height) {
    std::vector<rgb888> px(std::size_t(width) * std::size_t(height));
    framebuffer<rgb888> fb(px.data(), width, height);
    const rgb888 bg{255, 255, 255}, ink{30, 30, 30}, grid{225, 225, 225}, dot{200, 40, 40};
    clear(fb, bg);
    const int left = 60, right = width - 20, top = 36, bottom = height - 44;

    double xmax = 0.0, ymin = 1e300, ymax = -1e300;
    for (const plot_point& p : pts) {
        xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
    }
    if (pts.empty()) { xmax = 1.0; ymin = 0.0; ymax = 1.0; }
    xmax = xmax <= 0.0 ? 1.0 : xmax * 1.08;
    const double ys = nice_step(std::max(ymax - ymin, 1e-9), 6);
    ymin = std::floor(ymin / ys) * ys;
    ymax = std::ceil(ymax / ys) * ys + (ymax == ymin ? ys : 0.0);
    auto sx = [&](double x) { return left + static_cast<int>(std::lround((x / xmax) * (right - left))); };
    auto sy = [&](double y) { return bottom - static_cast<int>(std::lround((y - ymin) / (ymax - ymin) * (bottom - top))); };

    char buf[32];
    const double xs = nice_step(xmax, 8);
    for (double x = 0.0; x <= xmax + 1e-12; x += xs) {
        vline(fb, sx(x), top, bottom - top, grid);
        std::snprintf(buf, sizeof buf, "%g", x);
        draw_text(fb, sx(x) - text_width(buf) / 2, bottom + 6, buf, ink);
    }
    for (double y = ymin; y <= ymax + 1e-9; y += ys) {
        hline(fb, left, sy(y), right - left, grid);
        std::snprintf(buf, sizeof buf, "%g", y);
        draw_text(fb, left - 6 - text_width(buf), sy(y) - 3, buf, ink);
    }
    hline(fb, left, bottom, right - left, ink);
    vline(fb, left, top, bottom - top, ink);
    draw_text(fb, (left + right - text_width(x_label.c_str())) / 2, height - 18, x_label.c_str(), ink);
    draw_text(fb, 8, 8 + 12, y_label.c_str(), ink);
    draw_text(fb, (width - text_width(title.c_str(), 2)) / 2, 4, title.c_str(), ink, 2);
    for (const plot_point& p : pts) {
        const int x = sx(p.x), y = sy(p.y);
        fill_rect(fb, rect{x - 2, y - 2, x + 3, y + 3}, dot);
        draw_text(fb, x + 5, y - 9, p.label.c_str(), ink);
    }
    image_rgb out(width, height);
    for (std::size_t i = 0; i < px.size(); ++i) out.pixels[i] = px[i].to_rgb8();
    return out;
}

} // namespace q3d::sim
