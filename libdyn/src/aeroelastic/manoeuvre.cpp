// Manoeuvres: the trimmed flight, a lead-in march to its periodic state, then the march through the
// prescribed histories (manoeuvre.hpp).
#include "cbm/dyn/manoeuvre.hpp"
#include "numerics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "blade_loads.hpp"
#include "cbm/core/constants.hpp"
#include "cbm/error.hpp"
#include "flight_context.hpp"
#include "time_march.hpp"

namespace cbm::dyn {
namespace {
// Times within 1 ns are equal: the histories' times are written with a few decimals, and a step
// count must not round up for the last digit of duration / step [s].
constexpr double kTimeRounding = 1e-9;
}  // namespace
namespace {

using namespace detail;

/// Value and slope of a piecewise-linear history at t (held after the last time).
std::pair<double, double> history_at(const std::vector<double>& t, const std::vector<double>& v, double tq) {
  if (tq <= t.front()) return {v.front(), 0.0};
  if (tq >= t.back()) return {v.back(), 0.0};
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tq) - t.begin());
  const double slope = (v[k] - v[k - 1]) / (t[k] - t[k - 1]);
  return {v[k - 1] + slope * (tq - t[k - 1]), slope};
}

}  // namespace

void validate(const ManoeuvreSpec& m, const std::string& file) {
  if (!(std::isfinite(m.duration_s) && m.duration_s > 0.0))
    throw InputError(file, "manoeuvre.duration_s", fmt::format("{} s: must be a finite time > 0", m.duration_s));
  if (m.duration_s > 600.0)
    throw InputError(file, "manoeuvre.duration_s", fmt::format("{} s: at most 600 s (a manoeuvre, not a mission)", m.duration_s));
  if (m.t_s.size() < 2) throw InputError(file, "manoeuvre.t_s", "needs at least two times");
  if (m.t_s.front() != 0.0)
    throw InputError(file, "manoeuvre.t_s", fmt::format("starts at {} s: must start at 0", m.t_s.front()));
  for (std::size_t k = 1; k < m.t_s.size(); ++k)
    if (!(std::isfinite(m.t_s[k]) && m.t_s[k] > m.t_s[k - 1]))
      throw InputError(file, fmt::format("manoeuvre.t_s[{}]", k), fmt::format("{} s: times must increase", m.t_s[k]));
  if (m.t_s.back() + kTimeRounding < m.duration_s)
    throw InputError(file, "manoeuvre.t_s", fmt::format("ends at {} s, before duration_s {} s", m.t_s.back(), m.duration_s));
  struct Named {
    const char* key;
    const std::vector<double>* v;
    double lo, hi;  // physical range
  };
  const Named all[] = {{"pitch_rate_deg_s", &m.pitch_rate_deg_s, -90.0, 90.0},
                       {"load_factor", &m.load_factor, -1.0, 5.0},
                       {"theta0_deg", &m.theta0_deg, -30.0, 40.0},
                       {"theta1c_deg", &m.theta1c_deg, -30.0, 30.0},
                       {"theta1s_deg", &m.theta1s_deg, -30.0, 30.0}};
  for (const Named& n : all) {
    if (n.v->empty()) continue;
    if (n.v->size() != m.t_s.size())
      throw InputError(file, fmt::format("manoeuvre.{}", n.key),
                       fmt::format("has {} values for {} times in t_s", n.v->size(), m.t_s.size()));
    for (std::size_t k = 0; k < n.v->size(); ++k) {
      const double v = (*n.v)[k];
      if (!(std::isfinite(v) && v >= n.lo && v <= n.hi))
        throw InputError(file, fmt::format("manoeuvre.{}[{}]", n.key, k),
                         fmt::format("{}: outside the physical range {} .. {}", v, n.lo, n.hi));
    }
  }
}

ManoeuvreInstant manoeuvre_at(const ManoeuvreSpec& m, double t, const FlightResult& trim) {
  ManoeuvreInstant out;
  auto value = [&](const std::vector<double>& v, double held) { return v.empty() ? held : history_at(m.t_s, v, t).first; };
  if (!m.pitch_rate_deg_s.empty())
    std::tie(out.pitch_rate_deg_s, out.pitch_accel_deg_s2) = history_at(m.t_s, m.pitch_rate_deg_s, t);
  out.load_factor = value(m.load_factor, 1.0);
  out.theta0_deg = value(m.theta0_deg, trim.theta0_deg);
  out.theta1c_deg = value(m.theta1c_deg, trim.theta1c_deg);
  out.theta1s_deg = value(m.theta1s_deg, trim.theta1s_deg);
  return out;
}

ManoeuvreResult analyse_manoeuvre(const RotorModel& rotor, const AeroelasticInputs& in, const FlightSpec& flight,
                                  const ManoeuvreSpec& man, const AeroelasticOptions& opt, const ManoeuvreOptions& mo) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(man, rotor.name);
  if (mo.steps_per_rev < 36 || mo.output_every < 1 || mo.lead_in_revolutions < 0 || mo.inflow_sweeps < 1)
    throw InputError(rotor.name, "manoeuvre options",
                     "steps_per_rev >= 36, output_every >= 1, lead-in >= 0 revolutions, inflow_sweeps >= 1");
  ManoeuvreResult out;
  out.rotor = rotor.name;
  out.blades = rotor.blades;
  out.rpm = rotor.nominal_rpm;
  // The march runs on the periodic problem of the trim, which lives only inside the continuation.
  auto march = [&](const FlightContext& fc) {
    const PeriodicProblem& pb = fc.problem;
    const BladeAero& b = pb.blade();
    const int N = pb.blades();
    const double W = b.modal->omega;
    const FlightResult& trim = fc.result;
    TimeMarchOptions to;
    to.steps_per_rev = mo.steps_per_rev;
    to.max_revolutions = mo.lead_in_revolutions;
    to.tolerance = mo.lead_in_tolerance;
    to.max_sweeps = mo.inflow_sweeps;
    RotorMarch rm(pb, fc.solution.c, trim.perf.CT, to, fc.sections);
    rm.start_from(fc.solution);
    // Lead-in: the trim's controls until the march repeats (a rotor without lag damping keeps the
    // difference between the harmonic balance and the march as a free lag oscillation).
    if (mo.lead_in_revolutions > 0) {
      const MarchResult lead = march_to_periodic(pb, fc.solution.c, trim.perf.CT, to, fc.sections, &rm);
      out.lead_in_revolutions = lead.revolutions;
      out.lead_in_change = lead.change;
    }
    const double dt = rm.h() / W;  // [s] per step
    const int steps = static_cast<int>(std::ceil(man.duration_s / dt - kTimeRounding / dt));
    out.steps = steps;
    // Outputs: section loads at r/R 0.1..0.9, airloads at the stations nearest the pressure stations.
    const double L = b.sys->length, R = b.env.radius, hub = R - L;
    std::vector<double> s_out;
    for (int k = 1; k <= 9; ++k) {
      const double sk = k / 10.0 * R - hub;
      if (sk > kArcMargin * L && sk < L * (1 - kArcMargin)) {
        s_out.push_back(sk);
        out.section_loads.push_back({k / 10.0, {}, {}, {}});
      }
    }
    std::vector<std::size_t> air_at;
    for (const double ra : {0.675, 0.865, 0.965}) {
      std::size_t best = 0;
      for (std::size_t i = 0; i < b.stations->size(); ++i)
        if (std::abs((*b.stations)[i].r - ra) < std::abs((*b.stations)[best].r - ra)) best = i;
      air_at.push_back(best);
      out.airloads.push_back({(*b.stations)[best].r, {}, {}});
    }
    const bool cw = in.aero.clockwise;
    const double g_std = kStandardGravity;
    // The hub's normal acceleration (n - 1) g along the flight-frame vertical (up), hub frame.
    auto up = [](double shaft) { return Vector3d(-std::sin(shaft), 0.0, std::cos(shaft)); };
    // Algebraic inflow follows the mean forcing of each revolution (as in the lead-in).
    Eigen::VectorXd tau_sum = Eigen::VectorXd::Zero(rm.tau().size());
    HubMotion motion;
    auto record = [&](double t, const ManoeuvreInstant& mi) {
      out.t_s.push_back(t);
      out.psi_deg.push_back(std::fmod(rm.psi(), 2.0 * std::numbers::pi) / kDeg);
      out.pitch_rate_deg_s.push_back(mi.pitch_rate_deg_s);
      out.load_factor.push_back(mi.load_factor);
      out.theta0_deg.push_back(mi.theta0_deg);
      out.theta1c_deg.push_back(mi.theta1c_deg);
      out.theta1s_deg.push_back(mi.theta1s_deg);
      Vector6d hubl = Vector6d::Zero();
      for (int k = 0; k < N; ++k) {
        const InstantState st = rm.state(k);
        const BladeAero& bk = pb.blade(k);  // blade 0 stands for all unless they are dissimilar
        const std::vector<StationLoads> sl = station_results(bk, st);
        const BladeLoads bl =
            blade_loads(bk, st, rm.accel(k), sl, k == 0 ? std::span<const double>(s_out) : std::span<const double>());
        const double c = std::cos(st.psi), s = std::sin(st.psi);
        // Rotating -> hub frame: R(psi) v.
        hubl(0) += c * bl.root(0) - s * bl.root(1), hubl(1) += s * bl.root(0) + c * bl.root(1), hubl(2) += bl.root(2);
        hubl(3) += c * bl.root(3) - s * bl.root(4), hubl(4) += s * bl.root(3) + c * bl.root(4), hubl(5) += bl.root(5);
        if (k != 0) continue;
        const auto tip = tip_motion(b, st);
        out.tip_flap_m.push_back(tip[0]);
        out.tip_lag_m.push_back(tip[1]);
        out.tip_torsion_deg.push_back(tip[2] / kDeg);
        for (std::size_t i = 0; i < out.section_loads.size(); ++i) {
          out.section_loads[i].flap_moment_Nm.push_back(bl.at[i](4));
          out.section_loads[i].lag_moment_Nm.push_back(bl.at[i](5));
          out.section_loads[i].torsion_Nm.push_back(bl.at[i](3));
        }
        for (std::size_t a = 0; a < air_at.size(); ++a) {
          const StationLoads& l = sl[air_at[a]];
          const double c_n = l.coef.cl * l.tip_loss * std::cos(l.alpha) + l.coef.cd * std::sin(l.alpha);
          out.airloads[a].m2cn.push_back(l.mach * l.mach * c_n);
          out.airloads[a].m2cm.push_back(l.mach * l.mach * l.coef.cm);
        }
      }
      if (cw)
        for (int c6 : {1, 3, 5}) hubl(c6) = -hubl(c6);
      for (int c6 = 0; c6 < 6; ++c6) out.hub_loads[static_cast<std::size_t>(c6)].push_back(hubl(c6));
    };
    auto instant = [&](double t) {
      ManoeuvreInstant mi = manoeuvre_at(man, t, trim);
      // A clockwise rotor is solved as its mirror image: the body pitch rate is the same about y.
      Controls c = fc.solution.c;
      c.theta0 = mi.theta0_deg * kDeg, c.theta1c = mi.theta1c_deg * kDeg, c.theta1s = mi.theta1s_deg * kDeg;
      motion.w = Vector3d(0.0, mi.pitch_rate_deg_s * kDeg, 0.0);
      motion.dw = Vector3d(0.0, mi.pitch_accel_deg_s2 * kDeg, 0.0);
      motion.a = (mi.load_factor - 1.0) * g_std * up(c.shaft);
      return std::pair{mi, c};
    };
    record(0.0, instant(0.0).first);
    for (int j = 1; j <= steps; ++j) {
      const double t = j * dt;
      const auto [mi, c] = instant(t);
      tau_sum += rm.tau();
      rm.step(c, &motion);
      if (j % rm.steps() == 0) {
        rm.settle_algebraic_inflow(tau_sum / rm.steps());
        tau_sum.setZero();
      }
      if (j % mo.output_every == 0 || j == steps) record(t, mi);
    }
  };
  out.trim = detail::analyse_flight_then(rotor, in, flight, opt, march);
  if (!out.trim.converged)
    throw InputError(rotor.name, "flight", "the trim did not converge: no manoeuvre from it (cbm flight shows the residual)");
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace cbm::dyn
