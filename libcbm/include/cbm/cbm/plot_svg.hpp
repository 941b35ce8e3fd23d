#pragma once
// SVG line plots of spanwise properties (one or more series against r/R; the strength ratios).
#include <string>
#include <vector>

namespace cbm::section {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  bool log_y = false;  // logarithmic y axis (all values must be positive)
  std::vector<PlotSeries> series;
};

/// An SVG document [px] of the series against x (markers at the points, a legend on the right, ticks at round
/// values; whole decades on a log y axis, where values <= 0 are clamped to a tiny positive number).
std::string line_plot_svg(const PlotSpec& plot, int width_px = 800, int height_px = 480);

}  // namespace cbm::section

namespace cbm {
using namespace cbm::section;  // libcbm's names are reachable as cbm::X too
}  // namespace cbm
