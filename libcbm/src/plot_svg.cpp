// Line plots of spanwise properties, drawn with the toolkit's one SVG writer (cbm/core/svg.hpp).
#include "cbm/cbm/plot_svg.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "cbm/core/constants.hpp"
#include "cbm/core/svg.hpp"

namespace cbm::section {
namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

std::string num(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

std::string line_plot_svg(const PlotSpec& p, int W, int H) {
  const double left = 90, right = 170, top = 40, bottom = 55;
  // The data range (y as plotted: log10 on a log axis), padded 5 % in y.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto ty = [&](double y) { return p.log_y ? std::log10(std::max(y, kTinyPositive)) : y; };
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i])), y1 = std::max(y1, ty(s.y[i]));
    }
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y0 -= 0.5 * (std::abs(y0) + 1), y1 += 0.5 * (std::abs(y1) + 1);
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const plot::Axes a{left, top, W - left - right, H - top - bottom, x0, x1, y0, y1};

  plot::Svg svg(W, H);
  svg.text(W / 2.0, 22, p.title, 15, "middle");
  // Ticks at round values; whole decades on a log y axis.
  std::vector<double> yticks;
  if (p.log_y)
    for (double d = std::ceil(y0); d <= y1; d += 1.0) yticks.push_back(d);
  else
    yticks = plot::ticks(y0, y1, 6);
  for (double xv : plot::ticks(x0, x1, 8)) svg.text(a.px(xv), H - bottom + 18, num(xv), 12, "middle");
  for (double yv : yticks) {
    svg.text(left - 6, a.py(yv) + 4, num(p.log_y ? std::pow(10.0, yv) : yv), 12, "end");
    svg.line(left, a.py(yv), W - right, a.py(yv), "#ddd");
  }
  svg.rect(a.x0, a.y0, a.w, a.h, "#000");
  svg.text((left + W - right) / 2, H - 12, p.xlabel, 12, "middle");
  svg.text(18, (top + H - bottom) / 2, p.ylabel, 12, "middle", "#000", -90);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& sr = p.series[k];
    const char* c = kColours[k % std::size(kColours)];
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < sr.x.size(); ++i) pts.emplace_back(a.px(sr.x[i]), a.py(ty(sr.y[i])));
    svg.polyline(pts, c, 2);
    for (const auto& [x, y] : pts) svg.circle(x, y, 3, c);
    const double ly = top + 14 + 18.0 * static_cast<double>(k);
    svg.line(W - right + 12, ly, W - right + 32, ly, c, 2);
    svg.text(W - right + 38, ly + 4, sr.label, 12);
  }
  return svg.str();
}

}  // namespace cbm::section
