// UnsteadyAirfoil (cbm/aero/unsteady.hpp): one station's unsteady airfoil, the time step in order
// (input and rates, attached flow, separation and vortex, outputs) and the fall-back to the static
// table.
//
// Fall-back: the indicial and stall models describe forward flow at moderate angles. The outputs are
// blended to the static table (quasi-steady) with a smooth weight in |alpha| between 40 and 50 deg (as
// OpenFAST's UACutout of 45 deg does with its 5 deg blend), and beyond 50 deg, which covers the
// reverse flow of the retreating side (|alpha| > 90 deg), the state is reset to the steady state at each
// input: the history restarts from the table when the section comes back, and the jump of alpha across
// +-180 deg never enters the lags. The same holds for a section without relative speed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include <fmt/format.h>

#include "cbm/error.hpp"
#include "unsteady_internal.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::aero {
namespace {

using namespace detail;

// The state is plain data: the rotor keeps one per station and time point and copies them freely.
static_assert(std::is_trivially_copyable_v<UnsteadyState> && std::is_standard_layout_v<UnsteadyState>);

constexpr double kUnsteadyFull = 40.0 * kDeg;  // |alpha| up to which the unsteady model acts alone [rad]
constexpr double kUnsteadyNone = 50.0 * kDeg;  // |alpha| from which the static table acts alone [rad]

/// Weight of the unsteady model at alpha: 1 below kUnsteadyFull, 0 above kUnsteadyNone, quintic (C2).
double unsteady_weight(double alpha, double speed) {
  if (!(speed > 0.0)) return 0.0;
  const double x = std::abs(alpha);
  if (x <= kUnsteadyFull) return 1.0;
  if (x >= kUnsteadyNone) return 0.0;
  const double u = (x - kUnsteadyFull) / (kUnsteadyNone - kUnsteadyFull);
  return 1.0 - u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

void check_input(const SectionInput& in) {
  if (!std::isfinite(in.alpha) || !std::isfinite(in.pitch_rate) || !std::isfinite(in.speed) || !std::isfinite(in.mach) ||
      in.speed < 0.0 || in.mach < 0.0)
    throw NumericalError(
        fmt::format("unsteady airfoil: input alpha = {} rad, q = {}, V = {} m/s, Mach = {}: need finite "
                    "values, V and Mach >= 0",
                    in.alpha, in.pitch_rate, in.speed, in.mach));
}

UnsteadyCoefficients from_forces(double cn, double cc, double cm, double alpha) {
  UnsteadyCoefficients c;
  c.cn = cn;
  c.cc = cc;
  c.cm = cm;
  c.cl = cn * std::cos(alpha) + cc * std::sin(alpha);
  c.cd = cn * std::sin(alpha) - cc * std::cos(alpha);
  return c;
}

}  // namespace

struct UnsteadyAirfoil::Impl {
  UnsteadyModel model;
  StaticPolar polar;
  DynamicStallTable first, second;  // constants of the polar's two entries (LeishmanBeddoes)
  double chord, speed_of_sound;

  StepConstants constants(double mach) const {
    if (model != UnsteadyModel::LeishmanBeddoes) return step_constants(DynamicStallConstants{});
    const StepConstants a = step_constants(first.at(mach));
    if (polar.first() == polar.second()) return a;
    return mix(a, step_constants(second.at(mach)), polar.weight());
  }

  /// The static table's coefficients at the state's input.
  UnsteadyCoefficients quasi_steady(const SectionInput& in) const {
    const AttachedProperties p = polar.attached(in.mach);
    const StaticForces s = polar.forces(in.alpha, in.mach, p);
    UnsteadyCoefficients c;
    c.cl = s.cl, c.cd = s.cd, c.cm = s.cm, c.cn = s.cn, c.cc = s.cc, c.f = s.f;
    c.alpha_effective = in.alpha;
    return c;
  }

  UnsteadyCoefficients unsteady(const UnsteadyState& s, const StepConstants& k, const AttachedProperties& p,
                                const AttachedLoads& a) const {
    const StaticForces e = polar.forces(a.alpha_e, s.input.mach, p);
    double cn = e.cn + a.cn_nc, cc = e.cc, cm = e.cm + a.cm_nc;
    double f = e.f, cn_v = 0.0;
    if (model == UnsteadyModel::LeishmanBeddoes) {
      const SeparatedLoads sep = separated_loads(s, k, a, e);
      cn += sep.cn, cc += sep.cc, cm += sep.cm;
      f = s.f, cn_v = s.cn_vortex;
    }
    UnsteadyCoefficients c = from_forces(cn, cc, cm, s.input.alpha);
    c.f = f;
    c.alpha_effective = a.alpha_e;
    c.cn_vortex = cn_v;
    return c;
  }

  /// The coefficients of state s; `a` its attached loads when the caller has them (a step has).
  UnsteadyCoefficients evaluate(const UnsteadyState& s, const StepConstants& k, const AttachedProperties& p,
                                const AttachedLoads* a = nullptr) const {
    const double w = model == UnsteadyModel::QuasiSteady ? 0.0 : unsteady_weight(s.input.alpha, s.input.speed);
    if (w == 0.0) return quasi_steady(s.input);
    const UnsteadyCoefficients u = unsteady(s, k, p, a ? *a : attached_loads(model, s, k, p, chord, speed_of_sound));
    if (w == 1.0) return u;
    const UnsteadyCoefficients q = quasi_steady(s.input);
    auto mixd = [w](double x, double y) { return w * x + (1.0 - w) * y; };
    UnsteadyCoefficients c;
    c.cl = mixd(u.cl, q.cl), c.cd = mixd(u.cd, q.cd), c.cm = mixd(u.cm, q.cm);
    c.cn = mixd(u.cn, q.cn), c.cc = mixd(u.cc, q.cc), c.f = mixd(u.f, q.f);
    c.alpha_effective = mixd(u.alpha_effective, q.alpha_effective);
    c.cn_vortex = w * u.cn_vortex;
    return c;
  }

  UnsteadyState initial(const SectionInput& in) const {
    UnsteadyState s;
    s.input = in;
    s.input.alpha = wrap_angle(in.alpha);
    if (model != UnsteadyModel::LeishmanBeddoes || !(s.input.speed > 0.0)) return s;
    const StepConstants k = constants(in.mach);
    const AttachedProperties p = polar.attached(in.mach);
    steady_separation(s, k, p, attached_loads(model, s, k, p, chord, speed_of_sound), polar);
    return s;
  }
};

UnsteadyAirfoil::UnsteadyAirfoil(UnsteadyModel model, const AirfoilDistribution& airfoils, double r,
                                 const std::vector<DynamicStallTable>& constants, double chord, double speed_of_sound) {
  if (!(chord > 0.0) || !std::isfinite(chord))
    throw InputError("unsteady airfoil", "chord", fmt::format("{} m must be positive", chord));
  if (!(speed_of_sound > 0.0) || !std::isfinite(speed_of_sound))
    throw InputError("unsteady airfoil", "speed_of_sound", fmt::format("{} m/s must be positive", speed_of_sound));
  StaticPolar polar(airfoils, r, model != UnsteadyModel::QuasiSteady);
  DynamicStallTable first, second;
  if (model == UnsteadyModel::LeishmanBeddoes) {
    if (constants.size() != airfoils.models.size())
      throw InputError("unsteady airfoil", "dynamic_stall",
                       fmt::format("{} sets of constants for {} airfoils (leishman_beddoes needs one each)", constants.size(),
                                   airfoils.models.size()));
    first = constants[polar.first()];
    second = constants[polar.second()];
    validate(first, first.source.empty() ? std::string("dynamic-stall constants") : first.source);
    validate(second, second.source.empty() ? std::string("dynamic-stall constants") : second.source);
  }
  impl_ = std::make_shared<const Impl>(Impl{model, std::move(polar), std::move(first), std::move(second), chord, speed_of_sound});
}

UnsteadyAirfoil::UnsteadyAirfoil(UnsteadyModel model, const AirfoilModel& airfoil, const DynamicStallTable& constants,
                                 double chord, double speed_of_sound)
    : UnsteadyAirfoil(model, AirfoilDistribution{{0.0}, {airfoil}}, 0.0, {constants}, chord, speed_of_sound) {}

UnsteadyModel UnsteadyAirfoil::model() const { return impl_->model; }
double UnsteadyAirfoil::chord() const { return impl_->chord; }
double UnsteadyAirfoil::speed_of_sound() const { return impl_->speed_of_sound; }

UnsteadyState UnsteadyAirfoil::initial(const SectionInput& in) const {
  check_input(in);
  return impl_->initial(in);
}

UnsteadyCoefficients UnsteadyAirfoil::evaluate(const UnsteadyState& s) const {
  const Impl& m = *impl_;
  return m.evaluate(s, m.constants(s.input.mach), m.polar.attached(s.input.mach));
}

namespace {

/// What a step leaves for the coefficients at its end: whether it restarted from the steady state
/// (the static region), else the constants, attached-flow properties and loads it used.
struct Stepped {
  bool restarted = false;
  StepConstants k;
  AttachedProperties p;
  AttachedLoads a;
};

Stepped advance_state(const UnsteadyAirfoil::Impl& m, UnsteadyState& state, const SectionInput& next_in, double dt) {
  check_input(next_in);
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw NumericalError(fmt::format("unsteady airfoil: time step {} s must be positive", dt));
  Stepped out;
  SectionInput next = next_in;
  next.alpha = wrap_angle(next.alpha);
  if (m.model == UnsteadyModel::QuasiSteady || unsteady_weight(next.alpha, next.speed) == 0.0 ||
      unsteady_weight(state.input.alpha, state.input.speed) == 0.0) {
    // Static region at either end of the step (file header): restart from the steady state.
    state = m.initial(next);
    out.restarted = true;
    return out;
  }
  const UnsteadyState prev = state;
  state.input = next;
  state.alpha_rate = wrap_angle(next.alpha - prev.input.alpha) / dt;
  state.q_rate = (next.pitch_rate - prev.input.pitch_rate) / dt;
  const double ds = (prev.input.speed + next.speed) * dt / m.chord;  // semichords: 2 V_mean dt / c
  out.k = m.constants(next.mach);
  out.p = m.polar.attached(next.mach);
  advance_attached(m.model, state, ds, dt, out.k, m.chord, m.speed_of_sound);
  out.a = attached_loads(m.model, state, out.k, out.p, m.chord, m.speed_of_sound);
  if (m.model == UnsteadyModel::LeishmanBeddoes) advance_separation(state, prev, ds, out.k, out.p, out.a, m.polar);
  return out;
}

}  // namespace

UnsteadyCoefficients UnsteadyAirfoil::step(UnsteadyState& state, const SectionInput& next, double dt) const {
  const Impl& m = *impl_;
  const Stepped r = advance_state(m, state, next, dt);
  if (r.restarted) return m.evaluate(state, m.constants(state.input.mach), m.polar.attached(state.input.mach));
  return m.evaluate(state, r.k, r.p, &r.a);
}

void UnsteadyAirfoil::advance(UnsteadyState& state, const SectionInput& next, double dt) const {
  (void)advance_state(*impl_, state, next, dt);
}

}  // namespace cbm::aero
