// A self-contained log-log scatter plot drawn into an RGBA8 buffer: one panel
// per scene, one series per knob family, the Pareto front (points no other
// point beats in both time and error) ringed and joined.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::report {

struct PlotPoint {
    double x = 0, y = 0;  // both > 0 (the caller clamps zeros to a floor)
};

struct Series {
    std::string name;
    std::array<std::uint8_t, 3> color{0, 0, 0};
    std::vector<PlotPoint> points;
};

struct Panel {
    std::string title, x_label, y_label;
    std::vector<Series> series;
};

// Indices (series, point) of the Pareto front of a panel, by increasing x.
std::vector<std::array<std::size_t, 2>> pareto_front(const Panel& panel);

// Panels laid out in a grid of two columns; the image is width x height,
// tightly packed RGBA8, top row first.
std::vector<std::uint8_t> draw_plot(const std::vector<Panel>& panels, int width, int height);

}  // namespace tessera::report
