// Outputs of the pitching-airfoil driver (FORMATS.md section 11): airfoil.json with the keys of
// FORMATS.md and a units block, and airfoil_loops.svg, six panels (cl, cd, cm; cn, cc, separation point) against alpha with
// the upstroke, the downstroke and the static curve told apart.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cbm/aero/airfoil_run.hpp"
#include "cbm/core/svg.hpp"
#include "cbm/output_file.hpp"

namespace cbm::aero {
namespace {

using plot::Axes;
using plot::Svg;

constexpr const char* kUpstroke = "#1f77b4";
constexpr const char* kDownstroke = "#d62728";
constexpr const char* kStatic = "#555555";

struct Panel {
  const char* label;
  const std::vector<double>* loop;
  const std::vector<double>* table;
};

/// y range of a panel with 5 % padding (a flat series gets a small band).
void y_range(const Panel& p, double& lo, double& hi) {
  lo = INFINITY, hi = -INFINITY;
  for (const std::vector<double>* v : {p.loop, p.table})
    for (double y : *v)
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  constexpr double kFlat = 1e-9;  // a range below this is a constant series: pad by its size instead [-]
  const double pad = hi - lo > kFlat ? 0.05 * (hi - lo) : 0.05 * std::max(1.0, std::abs(hi));
  lo -= pad, hi += pad;
}

std::vector<std::pair<double, double>> points(const Axes& a, const std::vector<double>& x, const std::vector<double>& y,
                                              std::size_t from, std::size_t to) {
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = from; i <= to; ++i) p.emplace_back(a.px(x[i % x.size()]), a.py(y[i % y.size()]));
  return p;
}

void draw_panel(Svg& svg, Axes a, const Panel& p, const AirfoilRun& run, bool legend) {
  y_range(p, a.ymin, a.ymax);
  svg.axes(a, "alpha [deg]", p.label, 5, true);
  svg.clip_begin(a);
  svg.polyline(points(a, run.static_alpha_deg, *p.table, 0, p.table->size() - 1), kStatic, 1.6, "5,4");
  // The cycle starts at the mean going up: alpha increases over its first and last quarters (drawn
  // as one line through the wrap) and decreases over the middle half.
  const std::size_t n = run.alpha_deg.size(), q1 = n / 4, q3 = 3 * n / 4;
  svg.polyline(points(a, run.alpha_deg, *p.loop, q3, n + q1), kUpstroke, 2.0);
  svg.polyline(points(a, run.alpha_deg, *p.loop, q1, q3), kDownstroke, 2.0);
  svg.clip_end();
  if (!legend) return;
  const double lx = a.x0 + 10, ly = a.y0 + 16;
  const std::pair<const char*, const char*> items[] = {
      {kUpstroke, "upstroke"}, {kDownstroke, "downstroke"}, {kStatic, "static table"}};
  for (std::size_t i = 0; i < 3; ++i) {
    const double y = ly + 15.0 * static_cast<double>(i);
    svg.line(lx, y - 4, lx + 22, y - 4, items[i].first, 2.0, i == 2 ? "5,4" : "");
    svg.text(lx + 26, y, items[i].second, plot::TextStyle{11, "start", "#000", 0.0, false, true});
  }
}

}  // namespace

std::string airfoil_json(const AirfoilRun& run, int indent) {
  nlohmann::json j;
  j["mach"] = run.spec.mach;
  j["k"] = run.spec.k;
  j["alpha_deg"] = run.alpha_deg;
  j["cl"] = run.cl;
  j["cd"] = run.cd;
  j["cm"] = run.cm;
  j["cn"] = run.cn;
  j["cc"] = run.cc;
  j["static"] = {{"alpha_deg", run.static_alpha_deg}, {"cl", run.static_cl}, {"cd", run.static_cd}, {"cm", run.static_cm}};
  j["units"] = {{"mach", "-"},
                {"k", "- (reduced frequency omega c / (2 V))"},
                {"alpha_deg", "deg"},
                {"cl cd cm cn cc", "- (cl, cd relative to the free stream, cn, cc to the chord, cm about c/4 nose up)"}};
  return j.dump(indent);
}

void write_airfoil_svg(const AirfoilRun& run, const std::filesystem::path& file) {
  constexpr double kPanelW = 330, kPanelH = 240, kLeft = 70, kTop = 70, kGapX = 85, kGapY = 75;
  Svg svg(kLeft + 3 * kPanelW + 2 * kGapX + 30, kTop + 2 * kPanelH + kGapY + 55);
  const PitchingAirfoilSpec& s = run.spec;
  svg.text(kLeft, 28,
           fmt::format("{}: {}, M {:g}, alpha = {:g} + {:g} sin(omega t) deg, k {:g}", run.airfoil, to_string(s.model), s.mach,
                       s.alpha_mean_deg, s.alpha_amplitude_deg, s.k),
           plot::TextStyle{15, "start", "#000", 0.0, true});
  svg.text(kLeft, 48,
           fmt::format("pitch about the quarter chord; the last of {} cycles, {} steps a cycle; cl, cd relative to the free "
                       "stream, cm about c/4 nose up",
                       run.cycles, s.steps_per_cycle),
           plot::TextStyle{12, "start", "#444"});
  const Panel panels[] = {{"cl", &run.cl, &run.static_cl},       {"cd", &run.cd, &run.static_cd},
                          {"cm (c/4)", &run.cm, &run.static_cm}, {"cn", &run.cn, &run.static_cn},
                          {"cc", &run.cc, &run.static_cc},       {"separation point f", &run.f, &run.static_f}};
  const double xmin = run.static_alpha_deg.front(), xmax = run.static_alpha_deg.back();
  for (int i = 0; i < 6; ++i) {
    const double x0 = kLeft + (i % 3) * (kPanelW + kGapX), y0 = kTop + (i / 3) * (kPanelH + kGapY);
    draw_panel(svg, Axes{x0, y0, kPanelW, kPanelH, xmin, xmax, 0.0, 1.0}, panels[i], run, i == 0);
  }
  write_text_file(file, svg.str());
}

}  // namespace cbm::aero
