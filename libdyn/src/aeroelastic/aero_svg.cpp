// Pictures of hover and forward flight (FORMATS.md section 7): what an engineer looks at first.
//  hover:  CT against CP with momentum theory, figure of merit against CT/sigma, spanwise loading;
//  flight: tip response, section loads over the revolution, hub-load harmonics, and disk plots of the
//          angle of attack and M^2 cn (psi = 0 downstream at the bottom, advancing side on the right).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "cbm/core/svg.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/manoeuvre.hpp"
#include "cbm/error.hpp"
#include "cbm/output_file.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::dyn {
namespace {

using plot::Axes;
using plot::Svg;

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f", "#bcbd22"};

void save(const Svg& s, const std::filesystem::path& file) { write_text_file(file, s.str()); }

struct Series {
  std::vector<double> x, y;
  std::string label;
  std::string colour;
  std::string dash;
  bool markers = false;
};

void range(const std::vector<Series>& ss, double& lo, double& hi, bool use_x) {
  lo = INFINITY, hi = -INFINITY;
  for (const Series& s : ss)
    for (double v : use_x ? s.x : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  // A constant series gets a range of 5 % of its value (or an absolute 1e-9 at zero) so that the axis
  // is not degenerate; "constant" to the rounding of its samples.
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = std::max(1e-9, 0.05 * std::abs(hi));
    lo -= d, hi += d;
  } else {
    const double pad = 0.05 * (hi - lo);
    lo -= pad, hi += pad;
  }
}

Series curve(const std::vector<double>& x, const std::vector<double>& y, std::string label, const char* colour) {
  return {x, y, std::move(label), colour, "", false};
}

/// One panel of line series with a legend in its top-right corner.
void panel(Svg& svg, const Axes& a0, const std::vector<Series>& ss, const std::string& xlabel, const std::string& ylabel,
           const std::string& title, bool x_labels = true, std::optional<std::pair<double, double>> xr = {},
           bool legend_left = false) {
  Axes a = a0;
  if (xr)
    a.xmin = xr->first, a.xmax = xr->second;
  else
    range(ss, a.xmin, a.xmax, true);
  range(ss, a.ymin, a.ymax, false);
  svg.axes(a, xlabel, ylabel, 5, x_labels);
  svg.clip_begin(a);
  for (const Series& s : ss) {
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < s.x.size(); ++i) pts.emplace_back(a.px(s.x[i]), a.py(s.y[i]));
    svg.polyline(pts, s.colour, 1.8, s.dash);
    if (s.markers)
      for (const auto& p : pts) svg.circle(p.first, p.second, 2.5, s.colour);
  }
  svg.clip_end();
  svg.text(a.x0, a.y0 - 8, title, plot::TextStyle{13, "start", "#000", 0.0, true});
  double ly = a.y0 + 14;
  const double lx = legend_left ? a.x0 + 10 : a.x0 + a.w - 170;
  for (const Series& s : ss) {
    if (s.label.empty()) continue;
    svg.line(lx, ly - 4, lx + 22, ly - 4, s.colour, 2.0, s.dash);
    svg.text(lx + 26, ly, s.label, plot::TextStyle{11, "start", "#000", 0.0, false, true});
    ly += 15;
  }
}

/// A blue-white-red colour for t in [0, 1] (diverging, 0.5 white) or viridis-like ramp.
std::string colour_of(double t, bool diverging) {
  t = std::clamp(t, 0.0, 1.0);
  auto hex = [](double r, double g, double b) {
    return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(std::lround(255 * r)), static_cast<int>(std::lround(255 * g)),
                       static_cast<int>(std::lround(255 * b)));
  };
  if (diverging) {
    if (t < 0.5) {
      const double u = t / 0.5;
      return hex(0.13 + 0.87 * u, 0.30 + 0.70 * u, 0.70 + 0.30 * u);
    }
    const double u = (t - 0.5) / 0.5;
    return hex(1.0 - 0.25 * u, 1.0 - 0.85 * u, 1.0 - 0.85 * u);
  }
  // Dark blue -> teal -> yellow.
  static const double c[5][3] = {
      {0.27, 0.00, 0.33}, {0.23, 0.32, 0.55}, {0.13, 0.57, 0.55}, {0.37, 0.79, 0.38}, {0.99, 0.91, 0.14}};
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  return hex(c[i][0] + f * (c[i + 1][0] - c[i][0]), c[i][1] + f * (c[i + 1][1] - c[i][1]), c[i][2] + f * (c[i + 1][2] - c[i][2]));
}

/// Rotor disk: value[k][i] at azimuth psi_k (deg) and station r_i; psi = 0 at the bottom (downstream),
/// 90 deg on the right (advancing side of a counterclockwise rotor seen from above).
void disk(const std::filesystem::path& file, const std::string& title, const std::string& unit,
          const std::vector<double>& psi_deg, const std::vector<double>& r, const std::vector<std::vector<double>>& v,
          bool diverging, const std::string& subtitle, bool clockwise) {
  Svg svg(780, 640);
  const double cx = 340, cy = 340, Rpx = 250;
  // Colour range from the 2nd to the 98th percentile, so that the small reverse-flow region (angles
  // near +-180 deg) does not wash out the rest of the disk; values beyond take the end colours.
  std::vector<double> all;
  for (const auto& row : v)
    for (double x : row)
      if (std::isfinite(x)) all.push_back(x);
  std::sort(all.begin(), all.end());
  double lo = all.empty() ? 0.0 : all[static_cast<std::size_t>(0.02 * (all.size() - 1))];
  double hi = all.empty() ? 1.0 : all[static_cast<std::size_t>(0.98 * (all.size() - 1))];
  if (diverging) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m, hi = m;
  }
  if (!(hi > lo)) hi = lo + 1;
  // Cell edges: midpoints between stations and azimuths.
  std::vector<double> re(r.size() + 1);
  for (std::size_t i = 1; i < r.size(); ++i) re[i] = 0.5 * (r[i - 1] + r[i]);
  re.front() = std::max(0.0, r.front() - 0.5 * (r.size() > 1 ? r[1] - r[0] : 0.01));
  re.back() = std::min(1.0, r.back() + 0.5 * (r.size() > 1 ? r.back() - r[r.size() - 2] : 0.01));
  const std::size_t K = psi_deg.size();
  const double dpsi = 360.0 / K;
  auto pt = [&](double rr, double psi) {
    // psi from the bottom, counterclockwise seen from above (right = 90 deg).
    const double p = deg_to_rad(psi);
    const double side = clockwise ? -1.0 : 1.0;  // advancing side on the right for counterclockwise
    return std::pair<double, double>(cx + side * Rpx * rr * std::sin(p), cy + Rpx * rr * std::cos(p));
  };
  for (std::size_t k = 0; k < K; ++k) {
    const double p0 = psi_deg[k] - 0.5 * dpsi, p1 = psi_deg[k] + 0.5 * dpsi;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::vector<std::pair<double, double>> poly = {pt(re[i], p0), pt(re[i + 1], p0), pt(re[i + 1], 0.5 * (p0 + p1)),
                                                           pt(re[i + 1], p1), pt(re[i], p1)};
      svg.polygon(poly, colour_of((v[k][i] - lo) / (hi - lo), diverging));
    }
  }
  // Outline, azimuth labels, flight direction.
  std::vector<std::pair<double, double>> circle;
  for (int a = 0; a <= 360; a += 5) circle.push_back(pt(1.0, a));
  svg.polyline(circle, "#000", 1.2);
  for (int a : {0, 90, 180, 270}) {
    const auto p = pt(1.09, a);
    svg.text(p.first, p.second + 4, fmt::format("{} deg", a), 12, "middle");
  }
  svg.text(cx + Rpx + 30, cy - 14, clockwise ? "retreating" : "advancing", 11, "middle", "#555");
  svg.text(cx - Rpx - 28, cy - 14, clockwise ? "advancing" : "retreating", 11, "middle", "#555");
  svg.text(cx + 40, cy - Rpx - 12, "(flight direction: up)", 11, "start", "#555");
  svg.text(20, 26, title, plot::TextStyle{15, "start", "#000", 0.0, true});
  svg.text(20, 44, subtitle, 11, "start", "#333");
  // Colour bar.
  const double bx = 665, by = 120, bh = 400;
  for (int j = 0; j < 100; ++j)
    svg.rect(bx, by + bh - (j + 1) * bh / 100, 24, bh / 100 + 0.5, "none", colour_of((j + 0.5) / 100, diverging));
  svg.rect(bx, by, 24, bh, "#000");
  for (double t : plot::ticks(lo, hi, 6)) {
    const double y = by + bh - (t - lo) / (hi - lo) * bh;
    svg.line(bx + 24, y, bx + 30, y, "#000");
    svg.text(bx + 33, y + 4, fmt::format("{:g}", t), 11);
  }
  svg.text(bx, by - 10, unit, 12);
  svg.text(bx - 20, by + bh + 20, "colours: 2-98 % range", 10, "start", "#555");
  save(svg, file);
}

std::string subtitle(const FlightResult& f) {
  return fmt::format("{}: {} blades, {:g} rpm, mu {:.3f}, shaft {:.2f} deg, CT {:.5f}, trim {} ({}), {} harmonics, {} modes",
                     f.rotor, f.blades, f.rpm, f.mu, f.shaft_deg, f.perf.CT, to_string(f.trim_type),
                     f.converged ? "converged" : "NOT converged", f.harmonics, f.modes.size());
}

}  // namespace

void write_hover_svgs(const HoverResult& h, const std::filesystem::path& dir) {
  const std::string sub = fmt::format("{}: {} blades, {:g} rpm, solidity {:.4f}", h.rotor, h.blades, h.rpm, h.solidity);
  std::vector<const HoverPoint*> ok;
  for (const HoverPoint& p : h.points)
    if (p.converged && p.perf.CT > 0) ok.push_back(&p);
  {
    Svg svg(760, 520);
    Series model{{}, {}, "model", kColours[0], "", true},
        mt{{}, {}, "ideal: CT^1.5 / sqrt(2) (momentum theory, no profile drag)", "#555", "6,4", false};
    for (const HoverPoint* p : ok) model.x.push_back(p->perf.CT), model.y.push_back(p->perf.CP);
    if (!ok.empty()) {
      const double cmax = ok.back()->perf.CT;
      for (int i = 0; i <= 50; ++i) {
        const double c = cmax * i / 50.0;
        mt.x.push_back(c), mt.y.push_back(std::pow(c, 1.5) / std::sqrt(2.0));
      }
    }
    panel(svg, Axes{90, 70, 620, 380, 0, 1, 0, 1}, {model, mt}, "CT", "CP", "Hover: power against thrust", true, {}, true);
    svg.text(90, 490, sub, 11, "start", "#333");
    save(svg, dir / "hover_ct_cp.svg");
  }
  {
    Svg svg(760, 520);
    Series fm{{}, {}, "figure of merit", kColours[1], "", true};
    for (const HoverPoint* p : ok) fm.x.push_back(p->perf.CT / h.solidity), fm.y.push_back(p->figure_of_merit);
    panel(svg, Axes{90, 70, 620, 380, 0, 1, 0, 1}, {fm}, "CT / sigma", "figure of merit", "Hover: figure of merit");
    svg.text(90, 490, sub, 11, "start", "#333");
    save(svg, dir / "hover_figure_of_merit.svg");
  }
  {
    Svg svg(760, 760);
    std::vector<Series> load, aoa;
    // At most seven curves: every k-th point of a long sweep, and the last.
    const std::size_t step = std::max<std::size_t>(1, (ok.size() + 6) / 7);
    for (std::size_t i = 0; i < ok.size(); ++i) {
      if (i % step != 0 && i + 1 != ok.size()) continue;
      const HoverPoint& p = *ok[i];
      const std::string lab = fmt::format("theta0 {:.1f} deg", p.collective_deg);
      const char* col = kColours[i % 9];
      load.push_back({p.r, p.dct_dr, lab, col, "", false});
      aoa.push_back({p.r, p.alpha_deg, "", col, "", false});
    }
    panel(svg, Axes{90, 70, 620, 280, 0, 1, 0, 1}, load, "", "dCT / d(r/R)", "Hover: spanwise thrust loading", false,
          std::pair{0.0, 1.0}, true);
    panel(svg, Axes{90, 410, 620, 280, 0, 1, 0, 1}, aoa, "r / R", "angle of attack [deg]", "angle of attack", true,
          std::pair{0.0, 1.0});
    svg.text(90, 740, sub, 11, "start", "#333");
    save(svg, dir / "hover_spanwise.svg");
  }
}

void write_flight_svgs(const FlightResult& f, const std::filesystem::path& dir) {
  const std::string sub = subtitle(f);
  const std::pair<double, double> full{0.0, 360.0};
  std::vector<double> psi = f.psi_deg;
  auto closed = [&](std::vector<double> v) {  // one full revolution, 0..360
    if (!v.empty()) v.push_back(v.front());
    return v;
  };
  std::vector<double> psic = closed(psi);
  if (!psic.empty()) psic.back() = 360.0;
  {
    Svg svg(760, 900);
    panel(svg, Axes{90, 60, 620, 210, 0, 1, 0, 1}, {{psic, closed(f.tip_flap_m), "", kColours[0], "", false}}, "",
          "flap (up) [m]", "Tip response over the revolution", false, full);
    panel(svg, Axes{90, 320, 620, 210, 0, 1, 0, 1}, {{psic, closed(f.tip_lag_m), "", kColours[1], "", false}}, "",
          "lag (aft) [m]", "", false, full);
    panel(svg, Axes{90, 580, 620, 210, 0, 1, 0, 1}, {{psic, closed(f.tip_torsion_deg), "", kColours[2], "", false}},
          "azimuth psi [deg]", "elastic torsion [deg]", "", true, full);
    svg.text(90, 870, sub, 11, "start", "#333");
    save(svg, dir / "flight_tip_response.svg");
  }
  {
    Svg svg(760, 900);
    std::vector<Series> flap, lag, tor;
    for (std::size_t i = 0; i < f.section_loads.size(); ++i) {
      const SectionLoadSeries& s = f.section_loads[i];
      std::vector<double> m2, m3, m1;
      for (const Vector6d& l : s.loads) m1.push_back(l(3)), m2.push_back(l(4)), m3.push_back(l(5));
      const char* col = kColours[i % 9];
      const std::string lab = fmt::format("r/R {:.1f}", s.r);
      flap.push_back({psic, closed(m2), lab, col, "", false});
      lag.push_back({psic, closed(m3), "", col, "", false});
      tor.push_back({psic, closed(m1), "", col, "", false});
    }
    panel(svg, Axes{90, 60, 620, 210, 0, 1, 0, 1}, flap, "", "flap moment M2 [N m]", "Section loads over the revolution", false,
          full);
    panel(svg, Axes{90, 320, 620, 210, 0, 1, 0, 1}, lag, "", "lag moment M3 [N m]", "", false, full);
    panel(svg, Axes{90, 580, 620, 210, 0, 1, 0, 1}, tor, "azimuth psi [deg]", "torsion M1 [N m]", "", true, full);
    svg.text(90, 870, sub, 11, "start", "#333");
    save(svg, dir / "flight_section_loads.svg");
  }
  {
    // Hub-load harmonics: amplitudes over the steady thrust (forces) and torque (moments).
    Svg svg(860, 560);
    const double T = std::abs(f.hub_fixed.c[2].cos.at(0)), Q = std::abs(f.hub_fixed.c[5].cos.at(0));
    const std::size_t nh = f.hub_fixed.harmonics.size();
    const char* names[6] = {"Fx/T", "Fy/T", "Fz/T", "Mx/Q", "My/Q", "Mz/Q"};
    for (int g = 0; g < 2; ++g) {
      Axes a{90.0 + g * 390, 80, 330, 380, -0.5, static_cast<double>(nh) - 0.5, 0, 1};
      double vmax = 0;
      for (int c = 3 * g; c < 3 * g + 3; ++c)
        for (std::size_t n = 1; n < nh; ++n)
          vmax = std::max(vmax, f.hub_fixed.c[static_cast<std::size_t>(c)].amplitude(n) / (c < 3 ? T : Q));
      a.ymax = vmax > 0 ? 1.15 * vmax : 1.0;
      svg.axes(a, "harmonic n [per rev]", g == 0 ? "amplitude / T" : "amplitude / Q", 5, true);
      for (std::size_t n = 1; n < nh; ++n) {
        if (static_cast<int>(n) % f.blades == 0)
          svg.rect(a.px(n - 0.5), a.y0, a.px(n + 0.5) - a.px(n - 0.5), a.h, "none", "#fff3d6");
        for (int c = 0; c < 3; ++c) {
          const int comp = 3 * g + c;
          const double v = f.hub_fixed.c[static_cast<std::size_t>(comp)].amplitude(n) / (comp < 3 ? T : Q);
          const double x = a.px(n - 0.3 + 0.2 * c);
          svg.rect(x, a.py(v), a.px(0.18) - a.px(0.0), a.py(0) - a.py(v), "none", kColours[c]);
        }
      }
      for (int c = 0; c < 3; ++c) {
        svg.rect(a.x0 + 10 + 90 * c, a.y0 + 8, 12, 12, "none", kColours[c]);
        svg.text(a.x0 + 26 + 90 * c, a.y0 + 18, names[3 * g + c], 11);
      }
    }
    svg.text(90, 40,
             fmt::format("Hub loads in the fixed frame, all blades: harmonics 1..{} (N/rev shaded; {})", nh - 1,
                         f.tracking_tip_flap_m.empty() ? "others cancel" : "dissimilar blades: every harmonic"),
             plot::TextStyle{14, "start", "#000", 0.0, true});
    svg.text(90, 520,
             fmt::format("{}/rev: Fx/T {:.4f}, Fy/T {:.4f}, Fz/T {:.4f}, Mx/Q {:.4f}, My/Q {:.4f}, Mz/Q {:.4f}", f.blades,
                         f.vibratory[0], f.vibratory[1], f.vibratory[2], f.vibratory[3], f.vibratory[4], f.vibratory[5]),
             12);
    svg.text(90, 540, sub, 11, "start", "#333");
    save(svg, dir / "flight_hub_loads.svg");
  }
  if (!f.tracking_tip_flap_m.empty()) {
    // Track: each blade's mean tip flap against the blades' mean (what a tracking check shows) [mm].
    const std::vector<double>& z = f.tracking_tip_flap_m;
    const Track t = track(f);
    const double mean = t.mean_m;
    double dmax = 0.0;
    for (const double v : z) dmax = std::max(dmax, std::abs(v - mean) * 1e3);
    Svg svg(860, 420);
    Axes a{90, 70, 700, 270, 0.5, static_cast<double>(z.size()) + 0.5, -1.15 * std::max(dmax, 1e-3), 1.15 * std::max(dmax, 1e-3)};
    svg.axes(a, "blade", "mean tip flap - blades' mean [mm]", 5, false);
    for (std::size_t k = 0; k < z.size(); ++k) {
      const double d = (z[k] - mean) * 1e3, x = static_cast<double>(k + 1);
      svg.rect(a.px(x - 0.25), a.py(std::max(d, 0.0)), a.px(0.5) - a.px(0.0), std::abs(a.py(d) - a.py(0.0)), "none", kColours[0]);
      svg.text(a.px(x), d >= 0 ? a.py(d) - 5 : a.py(d) + 14, fmt::format("{:+.1f}", d), 11, "middle");
      svg.text(a.px(x), a.y0 + a.h + 16, fmt::format("{}", k + 1), 11, "middle");
    }
    svg.text(90, 40,
             fmt::format("Blade track (blade_differences): split {:.1f} mm, mean tip flap {:.3f} m", t.split_m * 1e3, mean),
             plot::TextStyle{14, "start", "#000", 0.0, true});
    svg.text(90, 390, sub, 11, "start", "#333");
    save(svg, dir / "flight_tracking.svg");
  }
  disk(dir / "flight_disk_alpha.svg", "Angle of attack over the rotor disk", "alpha [deg]", f.psi_deg, f.disk.r, f.disk.alpha_deg,
       true, sub, f.clockwise);
  disk(dir / "flight_disk_m2cn.svg", "Normal force M^2 cn over the rotor disk", "M^2 cn [-]", f.psi_deg, f.disk.r, f.disk.m2cn,
       false, sub, f.clockwise);
  if (f.unsteady == aero::UnsteadyModel::LeishmanBeddoes) {
    // Dynamic stall shows in the moment (moment stall) and where the flow separates.
    disk(dir / "flight_disk_m2cm.svg", "Pitching moment M^2 cm over the rotor disk (Leishman-Beddoes)", "M^2 cm [-]", f.psi_deg,
         f.disk.r, f.disk.m2cm, true, sub, f.clockwise);
    if (!f.disk.separation.empty())
      disk(dir / "flight_disk_separation.svg", "Trailing-edge separation point f (1 attached, 0 separated)", "f [-]", f.psi_deg,
           f.disk.r, f.disk.separation, false, sub, f.clockwise);
  }
}

void write_manoeuvre_svgs(const ManoeuvreResult& m, const std::filesystem::path& dir) {
  const std::string sub = fmt::format(
      "{}: {} blades, {:g} rpm; from the trim at mu {:.3f} (theta0 {:.2f}, theta1c {:.2f}, "
      "theta1s {:.2f} deg)",
      m.rotor, m.blades, m.rpm, m.trim.mu, m.trim.theta0_deg, m.trim.theta1c_deg, m.trim.theta1s_deg);
  const std::vector<double>& t = m.t_s;
  {
    Svg svg(860, 900);
    panel(svg, Axes{90, 60, 700, 150, 0, 1, 0, 1},
          {curve(t, m.pitch_rate_deg_s, "pitch rate [deg/s]", kColours[0]),
           curve(t, m.load_factor, "load factor [-]", kColours[1])},
          "", "input", "Manoeuvre inputs", false);
    panel(svg, Axes{90, 260, 700, 150, 0, 1, 0, 1},
          {curve(t, m.theta0_deg, "theta0", kColours[0]), curve(t, m.theta1c_deg, "theta1c", kColours[1]),
           curve(t, m.theta1s_deg, "theta1s", kColours[2])},
          "", "controls [deg]", "Controls", false);
    panel(svg, Axes{90, 460, 700, 150, 0, 1, 0, 1},
          {curve(t, m.hub_loads[0], "Fx", kColours[0]), curve(t, m.hub_loads[1], "Fy", kColours[1]),
           curve(t, m.hub_loads[2], "Fz", kColours[2])},
          "", "force [N]", "Hub forces (hub frame, all blades on the hub)", false);
    panel(svg, Axes{90, 660, 700, 150, 0, 1, 0, 1},
          {curve(t, m.hub_loads[3], "Mx", kColours[0]), curve(t, m.hub_loads[4], "My", kColours[1]),
           curve(t, m.hub_loads[5], "Mz", kColours[2])},
          "time [s]", "moment [N m]", "Hub moments");
    svg.text(90, 880, sub, 11, "start", "#333");
    save(svg, dir / "manoeuvre_hub_loads.svg");
  }
  {
    Svg svg(860, 900);
    panel(svg, Axes{90, 60, 700, 150, 0, 1, 0, 1},
          {curve(t, m.tip_flap_m, "flap [m]", kColours[0]), curve(t, m.tip_lag_m, "lag [m]", kColours[1])}, "", "tip [m]",
          "Blade 0 tip response", false);
    panel(svg, Axes{90, 260, 700, 150, 0, 1, 0, 1}, {curve(t, m.tip_torsion_deg, "elastic torsion", kColours[2])}, "",
          "torsion [deg]", "Tip elastic torsion", false);
    std::vector<Series> flap, tors;
    for (std::size_t i = 0; i < m.section_loads.size(); ++i) {
      const ManoeuvreSeries& s = m.section_loads[i];
      if (std::lround(s.r * 10) % 2 == 0) continue;  // r/R 0.1, 0.3, ..., 0.9: five curves
      const std::string lab = fmt::format("r/R {:.1f}", s.r);
      flap.push_back(curve(t, s.flap_moment_Nm, lab, kColours[i % 9]));
      tors.push_back(curve(t, s.torsion_Nm, lab, kColours[i % 9]));
    }
    panel(svg, Axes{90, 460, 700, 150, 0, 1, 0, 1}, flap, "", "flap moment [N m]", "Blade 0 flap bending moment", false);
    panel(svg, Axes{90, 660, 700, 150, 0, 1, 0, 1}, tors, "time [s]", "torsion [N m]", "Blade 0 torsion moment");
    svg.text(90, 880, sub, 11, "start", "#333");
    save(svg, dir / "manoeuvre_blade.svg");
  }
  {
    Svg svg(860, 560);
    std::vector<Series> cn, cm;
    for (std::size_t i = 0; i < m.airloads.size(); ++i) {
      const std::string lab = fmt::format("r/R {:.3f}", m.airloads[i].r);
      cn.push_back(curve(t, m.airloads[i].m2cn, lab, kColours[i % 9]));
      cm.push_back(curve(t, m.airloads[i].m2cm, lab, kColours[i % 9]));
    }
    panel(svg, Axes{90, 60, 700, 180, 0, 1, 0, 1}, cn, "", "M^2 cn [-]", "Blade 0 airloads: normal force", false);
    panel(svg, Axes{90, 300, 700, 180, 0, 1, 0, 1}, cm, "time [s]", "M^2 cm [-]", "pitching moment (quarter chord)");
    svg.text(90, 540, sub, 11, "start", "#333");
    save(svg, dir / "manoeuvre_airloads.svg");
  }
}

}  // namespace cbm::dyn
