// The unsteady airfoils of the lifting line coupled to the blade (unsteady_sections.hpp).
#include "unsteady_sections.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cbm/error.hpp"
#include "periodic.hpp"

namespace cbm::dyn::detail {
namespace {

constexpr int kMaxCycles = 60;  // revolutions a station may march before it is declared unsettled

aero::SectionInput blend(const aero::SectionInput& a, const aero::SectionInput& b, double t) {
  return {a.alpha + t * (b.alpha - a.alpha), a.pitch_rate + t * (b.pitch_rate - a.pitch_rate), a.speed + t * (b.speed - a.speed),
          a.mach + t * (b.mach - a.mach)};
}

/// One step of a station from its state to `next` over dt [s] in n equal sub-steps.
aero::UnsteadyCoefficients advance(const aero::UnsteadyAirfoil& a, aero::UnsteadyState& st, const aero::SectionInput& next,
                                   double dt, int n) {
  const aero::SectionInput from = st.input;
  for (int k = 1; k < n; ++k) a.advance(st, blend(from, next, static_cast<double>(k) / n), dt / n);
  return a.step(st, next, dt / n);
}

double difference(const aero::UnsteadyCoefficients& a, const aero::UnsteadyCoefficients& b) {
  return std::max({std::abs(a.cn - b.cn), std::abs(a.cc - b.cc), std::abs(a.cm - b.cm)});
}

}  // namespace

UnsteadySections::UnsteadySections(const std::vector<AeroStation>& stations, const AeroSpec& aero, const AeroEnvironment& env,
                                   const std::string& source)
    : model_(aero.unsteady), omega_(env.omega) {
  if (!active()) return;
  const std::vector<aero::DynamicStallTable> constants = aero.unsteady == aero::UnsteadyModel::LeishmanBeddoes
                                                             ? aero.stall_constants(source)
                                                             : std::vector<aero::DynamicStallTable>{};
  std::vector<aero::DynamicStallTable> per_airfoil = constants;
  if (per_airfoil.empty()) per_airfoil.assign(aero.airfoils.models.size(), aero::naca0012_dynamic_stall());
  for (const AeroStation& st : stations) {
    airfoils_.emplace_back(aero.unsteady, aero.airfoils, st.r, per_airfoil, st.chord, env.speed_of_sound);
    chord_.push_back(st.chord);
  }
}

int UnsteadySections::substeps(std::size_t i, double speed, double dpsi) const {
  const double semichords = 2.0 * speed * (dpsi / omega_) / chord_[i];
  return std::max(1, static_cast<int>(std::ceil(semichords / kMaxSemichords)));
}

UnsteadySections::Periodic UnsteadySections::periodic(const PeriodicProblem& pb, const PeriodicSolution& s, int points,
                                                      double tolerance) {
  const double repeat = std::max(tolerance, kRepeatTolerance);
  Periodic out;
  out.points = points;
  out.blades = pb.dissimilar() ? pb.blades() : 1;
  const std::size_t ns = airfoils_.size(), P = static_cast<std::size_t>(points);
  const std::size_t total = P * static_cast<std::size_t>(out.blades);
  out.flow.resize(total);
  for (int b = 0; b < out.blades; ++b)
    for (int j = 0; j < points; ++j)
      out.flow[b * P + static_cast<std::size_t>(j)] =
          station_flows(pb.blade(b), pb.instant_at(s, 2.0 * std::numbers::pi * j / points, b));
  out.coef.assign(total, std::vector<aero::UnsteadyCoefficients>(ns));
  out.delta.assign(total, std::vector<AirfoilCoefficients>(ns));
  const double dpsi = 2.0 * std::numbers::pi / points, dt = dpsi / omega_;
  const std::size_t states = ns * static_cast<std::size_t>(out.blades);
  if (warm_.size() != states) warm_.clear();
  const AirfoilDistribution& foils = *pb.blade().env.airfoils;
  const std::vector<AeroStation>& stations = *pb.blade().stations;
  for (std::size_t b = 0; b < static_cast<std::size_t>(out.blades); ++b)
    for (std::size_t i = 0; i < ns; ++i) {
      const aero::UnsteadyAirfoil& a = airfoils_[i];
      const auto flow = [&](int j) -> const aero::SectionFlow& { return out.flow[b * P + static_cast<std::size_t>(j)][i]; };
      double vmax = 0.0;
      for (int j = 0; j < points; ++j) vmax = std::max(vmax, flow(j).speed);
      const int n = substeps(i, vmax, dpsi);
      aero::UnsteadyState st = warm_.empty() ? a.initial(section_input(flow(0))) : warm_[b * ns + i];
      if (!warm_.empty()) st.input = section_input(flow(0));  // the start of this motion
      // March on, step k at azimuth k mod points; the state has settled when its coefficients repeat
      // after a revolution: at psi = 0 after the first (the start's, when the motion has not moved), then
      // at a check azimuth a quarter revolution in. The first revolution from the last motion's state
      // forgets that state within a few semichords, so one and a quarter revolutions usually suffice
      // where checks at psi = 0 (against the last motion's own coefficients there) need two. The
      // coefficients kept are the last revolution's.
      const int check = points / 4;  // 0 (psi = 0) on a grid too coarse for a quarter
      const aero::UnsteadyCoefficients start = a.evaluate(st);
      aero::UnsteadyState at_zero = st;
      aero::UnsteadyCoefficients last_check{};
      bool settled = false;
      int k = 0;
      while (!settled && k < kMaxCycles * points) {
        ++k;
        const int jj = k % points;
        out.coef[b * P + static_cast<std::size_t>(jj)][i] = advance(a, st, section_input(flow(jj)), dt, n);
        if (jj == 0) at_zero = st;
        const bool at_check = jj == check;
        if (k != points && !at_check) continue;
        const aero::UnsteadyCoefficients now = a.evaluate(st);
        if (k == points) settled = difference(now, start) <= repeat;
        if (at_check) {
          settled = settled || (k > points && difference(now, last_check) <= repeat);
          last_check = now;
        }
      }
      out.cycles = std::max(out.cycles, (k + points - 1) / points);
      out.converged = out.converged && settled;
      if (warm_.empty()) warm_.assign(states, at_zero);
      warm_[b * ns + i] = at_zero;
      for (int j = 0; j < points; ++j) {
        const aero::SectionFlow& f = flow(j);
        const AirfoilCoefficients q = aero::coefficients(foils, stations[i].r, f.alpha, f.mach);
        const aero::UnsteadyCoefficients& u = out.coef[b * P + static_cast<std::size_t>(j)][i];
        const double w = unsteady_weight(f.mach);
        out.delta[b * P + static_cast<std::size_t>(j)][i] = {w * (u.cl - q.cl), w * (u.cd - q.cd), w * (u.cm - q.cm)};
      }
    }
  return out;
}

std::vector<std::vector<AirfoilCoefficients>> UnsteadySections::increments(const Periodic& p, int every) {
  std::vector<std::vector<AirfoilCoefficients>> out;
  for (int b = 0; b < p.blades; ++b)
    for (int j = 0; j < p.points; j += every) out.push_back(p.delta[static_cast<std::size_t>(b * p.points + j)]);
  return out;
}

void MarchSections::start(const std::vector<aero::SectionFlow>& flows) {
  state_.clear();
  for (std::size_t i = 0; i < flows.size(); ++i) state_.push_back(s_.airfoil(i).initial(section_input(flows[i])));
  last_ = flows;
  trial_ = state_;
  trial_last_ = last_;
}

AirfoilCoefficients MarchSections::at(std::size_t i, const aero::SectionFlow& flow, const AirfoilCoefficients& quasi) const {
  aero::UnsteadyState st = state_[i];
  const double omega = s_.omega();
  const int n = s_.substeps(i, std::max(flow.speed, last_[i].speed), dpsi_);
  const aero::UnsteadyCoefficients c = advance(s_.airfoil(i), st, section_input(flow), dpsi_ / omega, n);
  trial_[i] = st;
  trial_last_[i] = flow;
  const double w = unsteady_weight(flow.mach);
  return {quasi.cl + w * (c.cl - quasi.cl), quasi.cd + w * (c.cd - quasi.cd), quasi.cm + w * (c.cm - quasi.cm)};
}

}  // namespace cbm::dyn::detail
