// host_sim/render/plot.hpp - a small scatter plot drawn with q3d's own 2D primitives and font.
#pragma once
#include <string>
#include <vector>

#include "image/image.hpp"

namespace q3d::sim {

struct plot_point {
    double x = 0.0, y = 0.0;
    std::string label;
};

// Axes from 0 (x) and from the data's range (y), ticks with values, one square marker and a label per
// point (placed so that no two labels and no label and marker overlap), the Pareto front (points no
// other beats in both smaller x and larger y) joined and marked in blue, the title at the top.
// Drawn through lib/'s draw2d.hpp and font.hpp into an RGB888 frame.
image_rgb scatter_plot(const std::vector<plot_point>& pts, const std::string& title, const std::string& x_label,
                       const std::string& y_label, int width = 720, int height = 480);

} // namespace q3d::sim
