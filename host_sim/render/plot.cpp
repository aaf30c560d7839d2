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

// Indices of the points no other point beats in both (less x, more y), by x.
std::vector<std::size_t> pareto_front(const std::vector<plot_point>& pts) {
    std::vector<std::size_t> idx(pts.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
        return pts[a].x != pts[b].x ? pts[a].x < pts[b].x : pts[a].y > pts[b].y;
    });
    std::vector<std::size_t> front;
    double best = -1e300;
    for (std::size_t i : idx)
        if (pts[i].y > best) {
            front.push_back(i);
            best = pts[i].y;
        }
    return front;
}

bool overlaps(const rect& a, const rect& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

// A label box for a marker at (x, y) that overlaps no box in `taken` and stays inside `area`: the
// first free one of 8 directions at growing distances (the nearest right of the marker first).
rect place_label(int x, int y, int w, int h, const std::vector<rect>& taken, const rect& area) {
    const int dirs[8][2] = {{1, 0}, {1, -1}, {1, 1}, {-1, 0}, {0, -1}, {0, 1}, {-1, -1}, {-1, 1}};
    for (int dist = 5; dist < 200; dist += 6)
        for (const auto& d : dirs) {
            const int lx = d[0] > 0 ? x + dist : (d[0] < 0 ? x - dist - w : x - w / 2);
            const int ly = d[1] > 0 ? y + dist : (d[1] < 0 ? y - dist - h : y - h / 2);
            const rect r{lx, ly, lx + w, ly + h};
            if (r.x0 < area.x0 || r.y0 < area.y0 || r.x1 > area.x1 || r.y1 > area.y1) continue;
            bool free = true;
            for (const rect& t : taken) free = free && !overlaps(r, t);
            if (free) return r;
        }
    return rect{x + 5, y - 9, x + 5 + w, y - 9 + h};  // nowhere free: the default spot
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
    // The Pareto front (no other mode both faster and more accurate): joined by a line, markers
    // larger and in another colour, named in the legend.
    const std::vector<std::size_t> front = pareto_front(pts);
    const rgb888 front_ink{20, 90, 200};
    for (std::size_t i = 1; i < front.size(); ++i)
        (void)draw_line(fb, sx(pts[front[i - 1]].x), sy(pts[front[i - 1]].y), sx(pts[front[i]].x),
                        sy(pts[front[i]].y), front_ink);
    std::vector<rect> taken;
    for (const plot_point& p : pts) taken.push_back(rect{sx(p.x) - 3, sy(p.y) - 3, sx(p.x) + 4, sy(p.y) + 4});
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const int x = sx(pts[i].x), y = sy(pts[i].y);
        const bool on_front = std::find(front.begin(), front.end(), i) != front.end();
        const int r = on_front ? 3 : 2;
        fill_rect(fb, rect{x - r, y - r, x + r + 1, y + r + 1}, on_front ? front_ink : dot);
        // Labels never overlap each other or a marker: each takes the nearest free spot, with a
        // leader line when that is away from its marker.
        const int w = text_width(pts[i].label.c_str()), h = 8;
        const rect lr = place_label(x, y, w, h, taken, rect{left + 1, top, right, bottom - 1});
        taken.push_back(rect{lr.x0 - 1, lr.y0 - 1, lr.x1 + 1, lr.y1 + 1});
        const int cx = (lr.x0 + lr.x1) / 2, cy = (lr.y0 + lr.y1) / 2;
        if (std::abs(cx - x) > w / 2 + 8 || std::abs(cy - y) > 12) (void)draw_line(fb, x, y, cx, cy, grid);
        draw_text(fb, lr.x0, lr.y0, pts[i].label.c_str(), on_front ? front_ink : ink);
    }
    draw_text(fb, right - text_width("blue: Pareto front") - 4, top + 4, "blue: Pareto front", front_ink);
    image_rgb out(width, height);
    for (std::size_t i = 0; i < px.size(); ++i) out.pixels[i] = px[i].to_rgb8();
    return out;
}

} // namespace q3d::sim
