// Manoeuvres (cbm/dyn/manoeuvre.hpp; FORMATS.md section 7 `manoeuvre`): the time march of every blade
// from the trimmed flight through prescribed hub motion and controls.
//  - Gyroscopic moment: a rotor of rigid clamped blades in vacuo pitched nose up at a slow rate q
//    needs the moment dH/dt = q y x (I_z Omega z) = I_z Omega q x from the shaft (rigid-body
//    dynamics), so the rotor puts Mx = -I_z Omega q on the hub, I_z = N m R^3 / 3 for uniform blades
//    of point masses on the axis (no rotary inertia). Steady for N >= 3; My stays zero.
//  - Load factor: the same rotor under a normal acceleration (n - 1) g with gravity on puts
//    Fz = -n g N m R on the hub (the blades' apparent weight).
//  - Constant histories: the march continues the trim's periodic state: its hub loads repeat from one
//    revolution to the next (1e-9 T) and equal the time-marched trimmed flight's within the step error
//    (a rigid flapping blade, one mode: the march has no numerical damping, so an elastic mode's
//    start-up transient would ring on in vacuo-like stiff blades and show in the in-plane forces).
//  - Staggered inflow step: its coupling error against the iterated sweeps is second order, of the
//    step error's size.
//  - Bad histories: one-line errors naming the key.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "aero_rotors.hpp"
#include "cbm/core/constants.hpp"
#include "cbm/dyn/manoeuvre.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn {
namespace {

using namespace cbm::aero;
using test::AeroRotor;

/// Mean of the last `n` values.
double tail_mean(const std::vector<double>& v, std::size_t n) {
  double s = 0.0;
  for (std::size_t k = v.size() - n; k < v.size(); ++k) s += v[k];
  return s / static_cast<double>(n);
}

FlightSpec hover_controls(double mu) {
  FlightSpec f;
  f.mu = mu;
  f.trim.type = TrimType::None;
  f.trim.controls_given = true;
  return f;
}

struct VacuumRotor {
  AeroRotor r = test::clamped_rigid_rotor(0.3, 4);
  VacuumRotor() { r.in.aero.air.density = 1e-12; }  // [kg/m^3]: the structure alone
  double omega() const { return r.nominal_rpm * 2.0 * std::numbers::pi / 60.0; }
  double blade_mass() const { return 10.0 * r.blade.radius; }                        // m R [kg]
  double Iz() const { return r.blades * 10.0 * std::pow(r.blade.radius, 3) / 3.0; }  // [kg m^2]
};

AeroelasticOptions small_model() {
  AeroelasticOptions o;
  o.elements = 6;
  o.modes = 4;
  return o;
}

TEST(Manoeuvre, SlowPitchUpNeedsTheGyroscopicMoment) {
  VacuumRotor v;
  ManoeuvreSpec m;
  m.duration_s = 1.0;
  m.t_s = {0.0, 0.4, 1.0};
  const double q_deg = 5.0;
  m.pitch_rate_deg_s = {0.0, q_deg, q_deg};  // a ramp, then held [deg/s]
  ManoeuvreOptions mo;
  mo.lead_in_revolutions = 2;
  mo.output_every = 1;
  const ManoeuvreResult res = analyse_manoeuvre(v.r, v.r.in, hover_controls(0.0), m, small_model(), mo);
  const std::size_t rev = static_cast<std::size_t>(mo.steps_per_rev);  // outputs of the last revolution
  const double expected = -v.Iz() * v.omega() * q_deg * kDeg;
  const double mx = tail_mean(res.hub_loads[3], rev), my = tail_mean(res.hub_loads[4], rev);
  std::printf("pitch rate %.1f deg/s: hub Mx %.6g N m (rigid body %.6g), My %.3g N m, after %d steps\n", q_deg, mx, expected, my,
              res.steps);
  EXPECT_NEAR(mx, expected, 1e-3 * std::abs(expected));
  EXPECT_LT(std::abs(my), 1e-3 * std::abs(expected));
  // In vacuo nothing damps the blades' elastic modes: the ramp's corners leave them ringing about the
  // mean (+-0.6 % of it here), which the mean over a revolution averages out.
  // The inputs are recorded as applied.
  EXPECT_NEAR(res.pitch_rate_deg_s.back(), q_deg, 1e-12);
  EXPECT_NEAR(res.t_s.back(), 1.0, 1.0 / (v.omega() / (2 * std::numbers::pi) * mo.steps_per_rev));
}

TEST(Manoeuvre, LoadFactorIsTheBladesApparentWeight) {
  VacuumRotor v;
  v.r.in.gravity = kStandardGravity;
  ManoeuvreSpec m;
  m.duration_s = 1.0;
  m.t_s = {0.0, 0.4, 1.0};
  m.load_factor = {1.0, 2.0, 2.0};
  ManoeuvreOptions mo;
  mo.lead_in_revolutions = 2;
  mo.output_every = 1;
  const ManoeuvreResult res = analyse_manoeuvre(v.r, v.r.in, hover_controls(0.0), m, small_model(), mo);
  const std::size_t rev = static_cast<std::size_t>(mo.steps_per_rev);
  const double W1 = v.r.blades * v.blade_mass() * kStandardGravity;
  const double fz0 = res.hub_loads[2].front(), fz = tail_mean(res.hub_loads[2], rev);
  std::printf("load factor 1 -> 2: hub Fz %.6g -> %.6g N (apparent weights %.6g, %.6g N)\n", fz0, fz, -W1, -2 * W1);
  EXPECT_NEAR(fz0, -W1, 1e-6 * W1);
  EXPECT_NEAR(fz, -2.0 * W1, 1e-4 * W1);
}

TEST(Manoeuvre, ConstantHistoriesContinueTheTrimmedFlight) {
  AeroRotor r = test::offset_rotor(8.0, -8.0, 0.05, InflowKind::Uniform, 3);
  FlightSpec f = hover_controls(0.25);
  f.trim.theta0_deg = 8.0, f.trim.theta1s_deg = -3.0;
  AeroelasticOptions o;
  o.elements = 8;
  o.modes = 1;
  ManoeuvreSpec m;
  m.duration_s = 0.5;
  m.t_s = {0.0, 0.5};  // every history held at the trim
  ManoeuvreOptions mo;
  mo.lead_in_revolutions = 200;
  mo.lead_in_tolerance = 1e-11;
  mo.output_every = 1;
  mo.steps_per_rev = 180;
  const ManoeuvreResult res = analyse_manoeuvre(r, r.in, f, m, o, mo);
  ASSERT_LT(res.lead_in_change, 1e-11) << "the lead-in must settle for this check";
  const std::size_t rev = static_cast<std::size_t>(mo.steps_per_rev);
  ASSERT_GE(res.t_s.size(), 2 * rev + 1);
  const double T = res.trim.perf.thrust_N;
  double rep = 0.0;
  for (int c = 0; c < 6; ++c)
    for (std::size_t k = 0; k + rev < res.t_s.size(); ++k)
      rep = std::max(
          rep, std::abs(res.hub_loads[static_cast<std::size_t>(c)][k + rev] - res.hub_loads[static_cast<std::size_t>(c)][k]));
  // The time-marched trimmed flight (the same march, its outputs from the revolution's harmonics).
  o.method = PeriodicMethod::TimeMarching;
  o.steps_per_rev = mo.steps_per_rev;
  o.march_tolerance = 1e-11;
  o.harmonics = 24;  // its outputs come from the harmonics of the march: enough that truncation is small
  const FlightResult tm = test::analyse_flight(r, f, o);
  ASSERT_TRUE(tm.converged);
  const double fz = tail_mean(res.hub_loads[2], rev), fx = tail_mean(res.hub_loads[0], rev);
  std::printf(
      "constant histories: revolution-to-revolution change %.2e T; mean Fz %.8g N, time-marched flight %.8g N (%.2e); "
      "Fx %.6g, %.6g N; harmonic balance thrust %.8g N\n",
      rep / T, fz, tm.hub_fixed.c[2].cos[0], fz / tm.hub_fixed.c[2].cos[0] - 1, fx, tm.hub_fixed.c[0].cos[0], T);
  EXPECT_LT(rep, 1e-9 * T);
  // The flight's outputs take the blade accelerations from the harmonics of the marched displacements,
  // the manoeuvre the Newmark accelerations themselves: they differ by the scheme's O(h^2) error
  // (measured 2.8e-5 T in Fz, 6.5e-5 T in Fx at 180 steps; more harmonics do not change it).
  EXPECT_NEAR(fz, tm.hub_fixed.c[2].cos[0], 1e-4 * T);
  EXPECT_NEAR(fx, tm.hub_fixed.c[0].cos[0], 1e-4 * T);
  EXPECT_NEAR(fz, T, 1e-3 * T);  // the harmonic balance's, within the two methods' difference
}

// The staggered blade-inflow step (one sweep, ManoeuvreOptions' default) against the sweeps iterated
// to convergence, on a pull-up with dynamic inflow: its error is second order in the step like the
// step's own (it falls about fourfold when the step is halved) and of the step error's size or below
// (measured here: 1.1 times the error of the iterated march at 180 against 360 steps a revolution,
// falling 4.1-fold at 360; on the UH-60A pull-up a fifth of the step error, docs/aeroelastic.md).
TEST(Manoeuvre, StaggeredInflowStepIsSecondOrder) {
  AeroRotor r = test::offset_rotor(8.0, -8.0, 0.05, InflowKind::PittPeters, 4);
  FlightSpec f = hover_controls(0.2);
  f.trim.theta0_deg = 8.0, f.trim.theta1s_deg = -3.0;
  AeroelasticOptions o;
  o.elements = 8;
  o.modes = 1;
  ManoeuvreSpec m;
  m.duration_s = 0.4;
  m.t_s = {0.0, 0.1, 0.4};
  m.pitch_rate_deg_s = {0.0, 10.0, 10.0};
  m.load_factor = {1.0, 1.5, 1.5};
  m.theta0_deg = {8.0, 10.0, 10.0};
  auto run = [&](int sweeps, int steps) {
    ManoeuvreOptions mo;
    mo.lead_in_revolutions = 2;
    mo.inflow_sweeps = sweeps;
    mo.steps_per_rev = steps;
    mo.output_every = steps / 180;
    return analyse_manoeuvre(r, r.in, f, m, o, mo);
  };
  const ManoeuvreResult staggered = run(1, 180), iterated = run(50, 180);
  const ManoeuvreResult staggered_fine = run(1, 360), fine = run(50, 360);
  ASSERT_EQ(staggered.t_s.size(), iterated.t_s.size());
  ASSERT_EQ(fine.t_s.size(), iterated.t_s.size());
  double coupling = 0.0, coupling_fine = 0.0, step = 0.0, T = 0.0;
  for (std::size_t k = 0; k < iterated.t_s.size(); ++k) {
    ASSERT_NEAR(fine.t_s[k], iterated.t_s[k], 1e-12);
    coupling = std::max(coupling, std::abs(staggered.hub_loads[2][k] - iterated.hub_loads[2][k]));
    coupling_fine = std::max(coupling_fine, std::abs(staggered_fine.hub_loads[2][k] - fine.hub_loads[2][k]));
    step = std::max(step, std::abs(fine.hub_loads[2][k] - iterated.hub_loads[2][k]));
    T = std::max(T, std::abs(iterated.hub_loads[2][k]));
  }
  std::printf(
      "staggered inflow step: Fz %.2e T from the iterated sweeps at 180 steps, %.2e T at 360 (ratio %.2f); the step's own "
      "error %.2e T\n",
      coupling / T, coupling_fine / T, coupling / coupling_fine, step / T);
  EXPECT_GT(coupling / coupling_fine, 3.0);  // second order: 4 in the limit
  EXPECT_LT(coupling, 2.0 * step);
}

TEST(Manoeuvre, BadHistoriesNameTheKey) {
  auto message = [](ManoeuvreSpec m) {
    try {
      validate(m, "rotor.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ManoeuvreSpec ok;
  ok.duration_s = 1.0;
  ok.t_s = {0.0, 1.0};
  EXPECT_EQ(message(ok), "accepted");
  ManoeuvreSpec m = ok;
  m.duration_s = 0.0;
  EXPECT_NE(message(m).find("manoeuvre.duration_s"), std::string::npos);
  m = ok;
  m.t_s = {0.0, 0.0};
  EXPECT_NE(message(m).find("manoeuvre.t_s[1]"), std::string::npos);
  m = ok;
  m.t_s = {0.5, 1.0};
  EXPECT_NE(message(m).find("must start at 0"), std::string::npos);
  m = ok;
  m.load_factor = {1.0};
  EXPECT_NE(message(m).find("manoeuvre.load_factor"), std::string::npos);
  m = ok;
  m.pitch_rate_deg_s = {0.0, NAN};
  EXPECT_NE(message(m).find("manoeuvre.pitch_rate_deg_s[1]"), std::string::npos);
  m = ok;
  m.duration_s = 2.0;
  EXPECT_NE(message(m).find("before duration_s"), std::string::npos);
  m = ok;
  m.load_factor = {1.0, 50.0};
  EXPECT_NE(message(m).find("physical range"), std::string::npos);
}

}  // namespace
}  // namespace cbm::dyn
