// Dissimilar blades (RotorModel::differences, FORMATS.md section 7 `blade_differences`): every blade
// solved in the harmonic balance with its own mass, stiffness and pitch offset.
//  - Nominal differences (every blade listed, all scales 1, no offset) reproduce the identical-blade
//    solution, blade 0 shifted, to the solver's tolerance.
//  - Mass imbalance: rigid clamped blades in vacuo, one blade (1 + eps) times heavier, put the extra
//    centrifugal force eps m S Omega^2 (S = integral of r over the blade: its first moment per unit
//    mass per length) on the hub, turning with the heavy blade: a 1/rev in-plane force Fx = F cos psi,
//    Fy = F sin psi (rigid-body mechanics); the other harmonics stay at the identical rotor's.
//    With Leishman-Beddoes sections, within the delta-airloads iteration's tolerance.
//  - Harmonic balance against time marching with one blade different (heavier, and a pitch offset):
//    the same periodic solution, blade by blade (track) and in the 1/rev hub loads they create.
//  - Bad differences: one-line errors naming the entry.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "aero_rotors.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn {
namespace {

using namespace cbm::aero;
using test::AeroRotor;
using test::analyse_flight;
using test::control_difference;
using test::given_controls;
using test::hub_difference;
using test::list_every_blade;

/// A wind-tunnel trim (thrust and zero 1/rev flapping) at mu, shaft angle [deg] and CT.
FlightSpec wind_tunnel(double mu, double shaft_deg, double ct) {
  FlightSpec f;
  f.mu = mu;
  f.shaft_deg = shaft_deg;
  f.trim.type = TrimType::WindTunnel;
  f.trim.ct = ct;
  return f;
}

TEST(Dissimilar, NominalDifferencesReproduceIdenticalBlades) {
  AeroRotor r = test::elastic_rotor(InflowKind::PittPeters, 4);
  const FlightSpec f = wind_tunnel(0.2, -3.0, 0.0065);
  AeroelasticOptions o;
  o.elements = 12;
  const FlightResult same = analyse_flight(r, f, o);
  ASSERT_TRUE(same.converged);
  list_every_blade(r);
  const FlightResult all = analyse_flight(r, f, o);
  ASSERT_TRUE(all.converged);
  const double T = same.perf.thrust_N;
  const double dc = control_difference(all, same);
  std::printf("nominal differences: controls %.1e deg, hub loads %.1e T apart; track split %.1e m\n", dc,
              hub_difference(all, same) / T,
              *std::max_element(all.tracking_tip_flap_m.begin(), all.tracking_tip_flap_m.end()) -
                  *std::min_element(all.tracking_tip_flap_m.begin(), all.tracking_tip_flap_m.end()));
  // Measured 2e-12 deg and 2e-12 T: the two Newton iterations end at the same point to round-off.
  EXPECT_LT(dc, 1e-8);  // deg
  EXPECT_LT(hub_difference(all, same), 1e-9 * T);
  ASSERT_EQ(all.tracking_tip_flap_m.size(), 4u);
  for (const double z : all.tracking_tip_flap_m) EXPECT_NEAR(z, all.tracking_tip_flap_m[0], 1e-9 * r.blade.radius);
  EXPECT_TRUE(same.tracking_tip_flap_m.empty());
}

TEST(Dissimilar, NominalDifferencesReproduceIdenticalBladesWithDynamicStall) {
  // Leishman-Beddoes sections on every blade: the delta-airloads iteration of the dissimilar rotor
  // takes another path to the same answer, within its tolerance on the increments (1e-5).
  AeroRotor r = test::elastic_rotor(InflowKind::PittPeters, 4);
  r.in.aero.lifting_line.unsteady = UnsteadyModel::LeishmanBeddoes;
  const FlightSpec f = wind_tunnel(0.3, -5.0, 0.008);
  AeroelasticOptions o;
  o.elements = 12;
  const FlightResult same = analyse_flight(r, f, o);
  ASSERT_TRUE(same.converged);
  r.differences.push_back({3, 1.0, 1.0, 0.0, {}});
  const FlightResult all = analyse_flight(r, f, o);
  ASSERT_TRUE(all.converged);
  const double dc = control_difference(all, same);
  const double dv = std::abs(all.vibratory[2] - same.vibratory[2]) / same.vibratory[2];
  std::printf(
      "nominal differences, Leishman-Beddoes: controls %.1e deg, 4/rev Fz/T %.1e apart (%d, %d delta-airloads solutions)\n", dc,
      dv, same.unsteady_iterations, all.unsteady_iterations);
  // Measured 2.2e-7 deg and 1.3e-5: the coupling tolerance's size.
  EXPECT_LT(dc, 2e-6);  // deg
  EXPECT_LT(dv, 2e-4);
}

TEST(Dissimilar, HeavyBladeGivesTheMassImbalanceForce) {
  AeroRotor r = test::clamped_rigid_rotor(0.3, 3);
  r.in.aero.air.density = 1e-12;      // [kg/m^3]: in vacuo, the structure alone
  const double eps = 0.05, m = 10.0;  // mass scale - 1 [-]; the blade's mass per length [kg/m]
  r.differences.push_back({1, 1.0 + eps, 1.0, 0.0, {}});
  AeroelasticOptions o;
  o.elements = 8;
  o.modes = 3;
  const FlightResult res = analyse_flight(r, given_controls(0.0, 0.0, 0.0), o);
  ASSERT_TRUE(res.converged);
  const double R = r.blade.radius, h = r.blade.hub_radius;
  const double Omega = r.nominal_rpm * 2.0 * std::numbers::pi / 60.0;
  const double F = eps * m * 0.5 * (R * R - h * h) * Omega * Omega;  // [N]
  const HarmonicSet& fx = res.hub_fixed.c[0];
  const HarmonicSet& fy = res.hub_fixed.c[1];
  std::printf("heavy blade (+%.0f %%): 1/rev Fx %.6g cos + %.6g sin, Fy %.6g cos + %.6g sin N; m e Omega^2 %.6g N\n", 100 * eps,
              fx.cos[1], fx.sin[1], fy.cos[1], fy.sin[1], F);
  // Measured 2e-6 F apart (the blades' elastic stretch under their own pull: the rigid blade's EA is
  // finite).
  EXPECT_NEAR(fx.cos[1], F, 1e-5 * F);  // the heavy blade is at psi = 0 at t = 0
  EXPECT_NEAR(fy.sin[1], F, 1e-5 * F);
  EXPECT_LT(std::abs(fx.sin[1]), 1e-9 * F);
  EXPECT_LT(std::abs(fy.cos[1]), 1e-9 * F);
  for (std::size_t n = 2; n < fx.cos.size(); ++n) EXPECT_LT(fx.amplitude(n), 1e-9 * F) << n << "/rev";
  EXPECT_LT(std::abs(fx.cos[0]), 1e-6 * F);  // no steady in-plane force
}

TEST(Dissimilar, HarmonicBalanceEqualsTimeMarchingWithOneBladeDifferent) {
  // Three blades on offset hinges, dynamic inflow; blade 2 heavier with a pitch offset. The same
  // linearised models in both methods (no linearisation updates).
  AeroRotor r = test::offset_rotor(8.0, -8.0, 0.05, InflowKind::PittPeters, 3);
  r.differences.push_back({2, 1.1, 1.0, 0.5, {}});
  AeroelasticOptions o;
  o.elements = 10;
  o.modes = 1;
  o.relinearisations = 0;
  const FlightSpec f = given_controls(0.2, 10.0, -4.0);
  const FlightResult hb = analyse_flight(r, f, o);
  ASSERT_TRUE(hb.converged);
  o.method = PeriodicMethod::TimeMarching;
  o.steps_per_rev = 360;
  const FlightResult tm = analyse_flight(r, f, o);
  ASSERT_TRUE(tm.converged);
  ASSERT_EQ(hb.tracking_tip_flap_m.size(), 3u);
  ASSERT_EQ(tm.tracking_tip_flap_m.size(), 3u);
  const double split = hb.tracking_tip_flap_m[1] - hb.tracking_tip_flap_m[0];
  double track = 0.0;
  for (std::size_t k = 0; k < 3; ++k) track = std::max(track, std::abs(hb.tracking_tip_flap_m[k] - tm.tracking_tip_flap_m[k]));
  const double fz1 = hb.hub_fixed.c[2].amplitude(1), fz1_tm = tm.hub_fixed.c[2].amplitude(1);
  std::printf(
      "one blade different: track split %.4f m, HB against TM %.2e of it; 1/rev Fz %.5g N (TM %.5g N, %.2e); CT %.6f / %.6f\n",
      split, track / std::abs(split), fz1, fz1_tm, fz1_tm / fz1 - 1, hb.perf.CT, tm.perf.CT);
  EXPECT_GT(std::abs(split), 1e-3 * r.blade.radius);  // the offset blade flies out of track
  // Measured: the track 3e-5 of the split apart, the 1/rev Fz 2.2e-4 (the march's step error at 360
  // steps, as in AeroPeriodic.HarmonicBalanceEqualsTimeMarching).
  EXPECT_LT(track, 2e-4 * std::abs(split));
  EXPECT_GT(fz1, 1e-3 * hb.perf.thrust_N);  // dissimilar blades put a 1/rev vertical force on the hub
  EXPECT_NEAR(fz1_tm, fz1, 1e-3 * fz1);
  EXPECT_NEAR(tm.perf.CT, hb.perf.CT, 2e-4 * hb.perf.CT);
}

TEST(Dissimilar, BadDifferencesNameTheEntry) {
  AeroRotor r = test::offset_rotor(8.0, -8.0, 0.05, InflowKind::Uniform, 3);
  auto message = [&](std::vector<BladeDifference> d) {
    AeroRotor q = r;
    q.differences = std::move(d);
    try {
      (void)analyse_flight(q, given_controls(0.2, 8.0, -3.0));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message({{4, 1.0, 1.0, 0.0, {}}}).find("blade_differences[0].blade"), std::string::npos);
  EXPECT_NE(message({{1, 1.0, 1.0, 0.0, {}}, {1, 1.1, 1.0, 0.0, {}}}).find("listed twice"), std::string::npos);
  EXPECT_NE(message({{2, -1.0, 1.0, 0.0, {}}}).find("mass_scale"), std::string::npos);
  EXPECT_NE(message({{2, 1.0, 0.0, 0.0, {}}}).find("stiffness_scale"), std::string::npos);
  EXPECT_NE(message({{2, 1.0, 1.0, 30.0, {}}}).find("pitch_offset_deg"), std::string::npos);
  r.in.aero.inflow.kind = InflowKind::VortexWake;
  EXPECT_NE(message({{2, 1.0, 1.0, 0.5, {}}}).find("vortex_wake"), std::string::npos);
}

}  // namespace
}  // namespace cbm::dyn
