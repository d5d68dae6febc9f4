#pragma once
// A small SVG line-chart writer for `imu-sim plot`: stacked panels sharing one time axis, each
// with its own y range, grid, tick labels and legend. Long series are reduced to the min and max
// of each pixel column, so spikes survive and files stay small.
#include <string>
#include <vector>

namespace imu_sim::svg {

struct Series {
    std::string label;
    std::string colour; ///< any SVG colour, e.g. "#1f77b4"
    std::vector<double> t;
    std::vector<double> y; ///< nan = gap
};

struct Panel {
    std::string title;
    std::string y_label;
    std::vector<Series> series;
};

/// The whole chart as an SVG document: `width` pixels wide, `panel_height` per panel.
std::string render(const std::string& title, const std::vector<Panel>& panels, int width = 1200,
                   int panel_height = 230);

} // namespace imu_sim::svg
