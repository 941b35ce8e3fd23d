// Rotor-fuselage coupling (AeroelasticOptions::coupled, `cbm flight --coupled`; FORMATS.md section
// 12): the airframe's modes solved with the rotor in the harmonic balance, the hub's motion driving
// the blades as the base motion of their roots.
//  - An infinitely heavy or infinitely stiff airframe gives the uncoupled solution (the hub does not
//    move).
//  - Two degrees of freedom: rigid blades (the rotor a rigid mass m_r on the hub for vertical motion)
//    on one vertical airframe mode of mass M, stiffness K, damping C = 2 zeta sqrt(K M), the air not
//    seeing the hub's motion (coupled_aerodynamics false). The rotor's N/rev aerodynamic force F0
//    (the uncoupled hub force) then reaches the airframe as
//      F = F0 (K - M w^2 + i w C) / (K - (M + m_r) w^2 + i w C),   w = N Omega,
//    (the rotor's inertia -m_r z'' added to F0; Den Hartog, Mechanical Vibrations, ch. 3: the
//    undamped vibration absorber turned around). Modes tuned near N/rev, on either side.
//  - The airframe's response in vibration.json is the file's modes without the blades under the
//    coupled hub loads: its hub acceleration satisfies the same closed form.
//  - The air sees the hub's plunge: the rotor's apparent mass gains the strip-theory damping.
//  - Harmonic balance against time marching with the airframe: the same periodic solution.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "aero_rotors.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/airframe.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn {
namespace {

using test::AeroRotor;
using test::analyse_flight;
using test::given_controls;
using test::hub_difference;
using test::list_every_blade;
using Complex = std::complex<double>;

/// One airframe mode with the hub shape `hub` (x, y, z, rx, ry, rz per unit coordinate), a pilot seat
/// moving as the hub's translation, no rotor mass in it.
std::shared_ptr<AirframeModel> one_mode(double freq_hz, double mass_kg, double zeta, const Vector6d& hub) {
  auto m = std::make_shared<AirframeModel>();
  m->name = "one mode";
  m->source = "test airframe";
  m->freq_hz = Eigen::VectorXd::Constant(1, freq_hz);
  m->gen_mass_kg = Eigen::VectorXd::Constant(1, mass_kg);
  m->damping = Eigen::VectorXd::Constant(1, zeta);
  m->hub_shapes = hub;
  AirframePoint seat{"pilot_seat", false, hub.head<3>()};
  m->points.push_back(seat);
  validate_airframe(*m);
  return m;
}

/// Three modes (vertical, pitch, lateral) of one airframe, scaled in mass and frequency.
std::shared_ptr<AirframeModel> three_modes(double mass_scale, double freq_scale) {
  auto m = std::make_shared<AirframeModel>();
  m->name = "three modes";
  m->source = "test airframe";
  m->freq_hz = freq_scale * Eigen::Vector3d(13.0, 17.0, 21.0);
  m->gen_mass_kg = mass_scale * Eigen::Vector3d(600.0, 800.0, 500.0);
  m->damping = Eigen::Vector3d::Constant(0.03);
  m->hub_shapes.resize(6, 3);
  m->hub_shapes.col(0) << 0.05, 0.0, 1.0, 0.0, 0.1, 0.0;
  m->hub_shapes.col(1) << 0.6, 0.0, -0.2, 0.0, 0.3, 0.0;
  m->hub_shapes.col(2) << 0.0, 1.0, 0.0, -0.25, 0.0, 0.05;
  AirframePoint seat{"pilot_seat", false, Eigen::MatrixXd(3, 3)};
  seat.shapes << 0.1, 0.5, 0.0, 0.0, 0.0, 0.8, 1.2, -0.4, 0.0;
  m->points.push_back(seat);
  validate_airframe(*m);
  return m;
}

std::string fmt_c(Complex c) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4f%+.4fi", c.real(), c.imag());
  return b;
}

/// a cos(n psi) + b sin(n psi) as the phasor a - i b of e^{i n psi}.
Complex phasor(const HarmonicSet& h, std::size_t n) { return {h.cos[n], -h.sin[n]}; }

TEST(AirframeCoupling, HeavyOrStiffAirframeGivesTheUncoupledSolution) {
  AeroRotor r = test::elastic_rotor(aero::InflowKind::PittPeters, 4);
  FlightSpec f;
  f.mu = 0.25;
  f.shaft_deg = -5.0;
  f.trim.type = TrimType::WindTunnel;
  f.trim.ct = 0.0065;
  AeroelasticOptions o;
  o.elements = 12;
  const FlightResult free = analyse_flight(r, f, o);
  ASSERT_TRUE(free.converged);
  o.coupled = true;
  const double T = free.perf.thrust_N;
  const double Fn = free.hub_fixed.c[2].amplitude(4);
  struct Case {
    const char* name;
    double mass, freq;
  };
  for (const Case& c :
       {Case{"nominal", 1.0, 1.0}, Case{"heavy (mass x 1e8)", 1e8, 1.0}, Case{"stiff (frequency x 1e4)", 1.0, 1e4}}) {
    r.in.airframe = three_modes(c.mass, c.freq);
    const FlightResult cpl = analyse_flight(r, f, o);
    ASSERT_TRUE(cpl.converged) << c.name;
    ASSERT_TRUE(cpl.vibration) << c.name;
    const double d = hub_difference(cpl, free);
    std::printf("%-24s hub loads %.2e T from the uncoupled (4/rev Fz %.3f -> %.3f N), %d iterations\n", c.name, d / T, Fn,
                cpl.hub_fixed.c[2].amplitude(4), cpl.iterations);
    if (c.mass > 1.0 || c.freq > 1.0) {
      // The hub moves by F / (m w^2) or F / (m omega^2): 1e-8 of the nominal's.
      EXPECT_LT(d, 1e-7 * T) << c.name;
    } else {
      EXPECT_GT(d, 1e-4 * T) << "the nominal airframe changes the hub loads";
    }
  }
}

TEST(AirframeCoupling, TwoDegreesOfFreedomClosedForm) {
  // Rigid clamped blades (flap frequency ~1000 Omega): for vertical hub motion the rotor is a rigid mass.
  // Three blades: the linear airfoil's loads on a blade carry harmonics up to 3 (pitch 1/rev times the
  // tangential speed squared), so 3/rev reaches the hub.
  AeroRotor r = test::clamped_rigid_rotor(0.3, 3);
  // No reverse flow on the lifting span (root cutout 0.3 R > mu): the airloads are smooth in azimuth,
  // so their harmonics above the grid's do not alias onto N/rev (a lift that jumps where the flow
  // reverses puts 1/n harmonics everywhere, and the hub loads of grids of 32 and 72 points then
  // differ by 1e-3).
  r.in.aero.lifting_line.root_cutout = 0.3;
  const double W = r.nominal_rpm * 2.0 * std::numbers::pi / 60.0, w = 3.0 * W;
  const double m_r = 3 * 10.0 * r.blade.radius;  // 10 kg/m over the blade
  const FlightSpec f = given_controls(0.25, 8.0, -4.0);
  AeroelasticOptions o;
  o.elements = 8;
  const FlightResult free = analyse_flight(r, f, o);
  ASSERT_TRUE(free.converged);
  const Complex F0 = phasor(free.hub_fixed.c[2], 3);
  ASSERT_GT(std::abs(F0), 1.0);
  o.coupled = true;
  o.coupled_aerodynamics = false;
  const double M = 2.0 * m_r, zeta = 0.02;
  for (const double tune : {0.9, 1.1}) {
    // Coupled resonance sqrt(K / (M + m_r)) = tune * 3 Omega.
    const double K = (M + m_r) * std::pow(tune * w, 2);
    const double wa = std::sqrt(K / M), C = 2.0 * zeta * std::sqrt(K * M);
    Vector6d hub;
    hub << 0, 0, 1, 0, 0, 0;
    r.in.airframe = one_mode(wa / (2 * std::numbers::pi), M, zeta, hub);
    const FlightResult cpl = analyse_flight(r, f, o);
    ASSERT_TRUE(cpl.converged);
    const Complex jw(0.0, w);
    const Complex expect = F0 * (K - M * w * w + jw * C) / (K - (M + m_r) * w * w + jw * C);
    const Complex got = phasor(cpl.hub_fixed.c[2], 3);
    std::printf("tune %.1f: 3/rev Fz %.3f N uncoupled, %.3f N coupled, closed form %.3f N (%.1e apart)\n", tune, std::abs(F0),
                std::abs(got), std::abs(expect), std::abs(got - expect) / std::abs(expect));
    const Complex z = got / (K - M * w * w + jw * C);
    std::printf("  effective rotor mass %s kg (m_r %.3f)\n", fmt_c((got - F0) / (w * w * z)).c_str(), m_r);
    // Measured 6e-6 (effective mass 150.0005 kg): the blades are stiff, not rigid.
    EXPECT_LT(std::abs(got - expect), 3e-5 * std::abs(expect));
    ASSERT_EQ(cpl.warnings.size(), 1u);  // the file's rotor mass (0) is below the blades'
    EXPECT_NE(cpl.warnings[0].find("rotor_mass_kg"), std::string::npos) << cpl.warnings[0];
    // The other components stay (the collective vertical motion loads no other).
    for (const std::size_t c : {0u, 1u, 3u, 4u, 5u})
      EXPECT_LT(std::abs(phasor(cpl.hub_fixed.c[c], 3) - phasor(free.hub_fixed.c[c], 3)), 1e-6 * free.perf.thrust_N) << c;
    // vibration.json: the mode under the coupled hub force, z'' = -w^2 F / (K - M w^2 + i w C).
    ASSERT_TRUE(cpl.vibration);
    const PointHarmonic& seat = cpl.vibration->points.at(0).harmonics.at(0);
    const Complex az(seat.accel_g[2].cos, -seat.accel_g[2].sin);
    const Complex expect_az = -w * w * expect / (K - M * w * w + jw * C) / 9.80665;
    EXPECT_LT(std::abs(az - expect_az), 3e-5 * std::abs(expect_az));
  }
}

TEST(AirframeCoupling, TheAirDampsTheHubsPlunge) {
  // The same rigid rotor with the air seeing the hub move: a plunge velocity z' changes each section's
  // angle of attack by -z' / U_T, its lift by -(1/2) rho c a U_T z' (small angles), so the rotor
  // resists the plunge with C_a = N (1/2) rho c a Omega (R^2 - r0^2) / 2 (the forward-flight part of
  // U_T cancels between the blades): the rotor's apparent mass on the hub m_r - i C_a / w.
  AeroRotor r = test::clamped_rigid_rotor(0.3, 3);
  r.in.aero.lifting_line.root_cutout = 0.3;
  const double W = r.nominal_rpm * 2.0 * std::numbers::pi / 60.0, w = 3.0 * W, R = r.blade.radius;
  const double m_r = 3 * 10.0 * R, r0 = 0.3 * R;
  const double Ca = 3 * 0.5 * r.in.aero.air.density * 0.3 * 5.73 * W * (R * R - r0 * r0) / 2.0;
  FlightSpec f = given_controls(0.2, 8.0, -4.0);
  f.trim.theta0_deg = 4.0, f.trim.theta1s_deg = -2.0;  // small angles
  AeroelasticOptions o;
  o.elements = 8;
  const FlightResult free = analyse_flight(r, f, o);
  ASSERT_TRUE(free.converged);
  const Complex F0 = phasor(free.hub_fixed.c[2], 3);
  o.coupled = true;
  const double M = 2.0 * m_r, zeta = 0.02, K = (M + m_r) * std::pow(1.1 * w, 2);
  Vector6d hub;
  hub << 0, 0, 1, 0, 0, 0;
  r.in.airframe = one_mode(std::sqrt(K / M) / (2 * std::numbers::pi), M, zeta, hub);
  const FlightResult cpl = analyse_flight(r, f, o);
  ASSERT_TRUE(cpl.converged);
  const Complex jw(0.0, w), got = phasor(cpl.hub_fixed.c[2], 3);
  const Complex z = got / (K - M * w * w + jw * 2.0 * zeta * std::sqrt(K * M));
  const Complex m_app = (got - F0) / (w * w * z);
  std::printf("apparent rotor mass %s kg: m_r %.1f kg, C_a %.1f N s/m against %.1f N s/m by strip theory\n", fmt_c(m_app).c_str(),
              m_r, -m_app.imag() * w, Ca);
  // Measured 150.0005 kg and 0.12 % below strip theory (the small-angle approximations).
  EXPECT_NEAR(m_app.real(), m_r, 1e-3 * m_r);
  EXPECT_NEAR(-m_app.imag() * w, Ca, 0.01 * Ca);
}

TEST(AirframeCoupling, NominalDifferencesReproduceIdenticalBlades) {
  // Every blade solved (blade_differences, all scales 1): the airframe then carries every harmonic
  // and each blade its own motion, and the solution is the identical blades' to the solver's tolerance;
  // one blade heavier puts 1/rev on the hub and the airframe responds at 1/rev.
  AeroRotor r = test::elastic_rotor(aero::InflowKind::PittPeters, 4);
  r.in.airframe = three_modes(1.0, 1.0);
  const FlightSpec f = given_controls(0.25, 8.0, -4.0);
  AeroelasticOptions o;
  o.elements = 12;
  o.coupled = true;
  const FlightResult same = analyse_flight(r, f, o);
  ASSERT_TRUE(same.converged);
  list_every_blade(r);
  const FlightResult all = analyse_flight(r, f, o);
  ASSERT_TRUE(all.converged);
  const double T = same.perf.thrust_N;
  ASSERT_TRUE(all.vibration);
  const std::vector<int> expect{1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(all.vibration->harmonics, expect);
  const double a4 = same.vibration->points[0].harmonics[0].accel_g[2].amplitude();
  const double a4_all = all.vibration->points[0].harmonics[3].accel_g[2].amplitude();
  const double a1 = all.vibration->points[0].harmonics[0].accel_g[2].amplitude();
  std::printf("nominal differences, coupled: hub loads %.1e T apart, 4/rev pilot seat %.6f g against %.6f g, 1/rev %.1e g\n",
              hub_difference(all, same) / T, a4_all, a4, a1);
  EXPECT_LT(hub_difference(all, same), 1e-9 * T);
  EXPECT_NEAR(a4_all, a4, 1e-8 * a4);
  EXPECT_LT(a1, 1e-8 * a4);
  r.differences[1].mass_scale = 1.05;
  const FlightResult heavy = analyse_flight(r, f, o);
  ASSERT_TRUE(heavy.converged);
  const double h1 = heavy.vibration->points[0].harmonics[0].accel_g[2].amplitude();
  std::printf("blade 2 5 %% heavier: 1/rev pilot seat %.4f g (4/rev %.4f g)\n", h1,
              heavy.vibration->points[0].harmonics[3].accel_g[2].amplitude());
  EXPECT_GT(h1, 1e-3 * a4);
}

TEST(AirframeCoupling, ClockwiseRotorOnTheMirroredAirframe) {
  // The mirror image (y -> -y) of a counterclockwise rotor on an airframe is the clockwise rotor on
  // the mirrored airframe (hub shapes x, -y, z, -rx, ry, -rz; points x, -y, z; hub_to_airframe
  // conjugated): the same accelerations, the lateral ones mirrored.
  AeroRotor r = test::elastic_rotor(aero::InflowKind::PittPeters, 4);
  // A mode that moves the hub laterally and vertically at once: no mirror symmetry of its own (each
  // mode of three_modes alone is symmetric or antisymmetric, which a sign of its coordinate absorbs).
  auto asym = std::make_shared<AirframeModel>(*three_modes(1.0, 1.0));
  asym->hub_shapes.col(0) << 0.05, 0.4, 1.0, 0.2, 0.1, 0.03;
  asym->points[0].shapes.col(0) << 0.1, 0.3, 1.2;
  validate_airframe(*asym);
  r.in.airframe = asym;
  const FlightSpec f = given_controls(0.25, 8.0, -4.0);
  AeroelasticOptions o;
  o.elements = 12;
  o.coupled = true;
  const FlightResult ccw = analyse_flight(r, f, o);
  ASSERT_TRUE(ccw.converged);
  auto m = std::make_shared<AirframeModel>(*r.in.airframe);
  const Eigen::Vector3d mv(1, -1, 1), mr(-1, 1, -1);
  for (int i = 0; i < m->modes(); ++i) {
    m->hub_shapes.col(i).head<3>() = m->hub_shapes.col(i).head<3>().cwiseProduct(mv);
    m->hub_shapes.col(i).tail<3>() = m->hub_shapes.col(i).tail<3>().cwiseProduct(mr);
  }
  m->points[0].shapes = mv.asDiagonal() * m->points[0].shapes;
  m->hub_to_airframe = mv.asDiagonal() * m->hub_to_airframe * mv.asDiagonal();
  validate_airframe(*m);
  r.in.airframe = m;
  r.in.aero.clockwise = true;
  const FlightResult cw = analyse_flight(r, f, o);
  ASSERT_TRUE(cw.converged);
  const PointHarmonic& a = ccw.vibration->points[0].harmonics[0];
  const PointHarmonic& b = cw.vibration->points[0].harmonics[0];
  for (int c = 0; c < 3; ++c) {
    const double sign = c == 1 ? -1.0 : 1.0;
    EXPECT_NEAR(b.accel_g[c].cos, sign * a.accel_g[c].cos, 1e-9 * a.accel_g[2].amplitude()) << c;
    EXPECT_NEAR(b.accel_g[c].sin, sign * a.accel_g[c].sin, 1e-9 * a.accel_g[2].amplitude()) << c;
  }
}

TEST(AirframeCoupling, RefusesWhatItCannotSolve) {
  AeroRotor r = test::elastic_rotor(aero::InflowKind::PittPeters, 4);
  AeroelasticOptions o;
  o.elements = 8;
  o.coupled = true;
  const FlightSpec f = given_controls(0.2, 8.0, -4.0);
  try {
    analyse_flight(r, f, o);
    ADD_FAILURE() << "no airframe accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("airframe"), std::string::npos) << e.what();
  }
  r.in.aero.inflow.kind = aero::InflowKind::VortexWake;
  r.in.airframe = three_modes(1.0, 1.0);
  EXPECT_THROW(analyse_flight(r, f, o), InputError);
}

TEST(AirframeCoupling, HarmonicBalanceAgainstTimeMarching) {
  // The same periodic solution by both methods, on the elastic rotor (given controls: the march does
  // not trim) on the three-mode airframe, the air seeing the hub move; the same linearised models.
  AeroRotor r = test::elastic_rotor(aero::InflowKind::PittPeters, 4);
  r.in.airframe = three_modes(1.0, 1.0);
  const FlightSpec f = given_controls(0.25, 8.0, -4.0);
  AeroelasticOptions o;
  o.elements = 12;
  o.coupled = true;
  o.relinearisations = 0;  // the march keeps the first linearisation
  o.harmonics = 16;        // the harmonic balance's truncation below the march's step error
  const FlightResult hb = analyse_flight(r, f, o);
  ASSERT_TRUE(hb.converged);
  o.method = PeriodicMethod::TimeMarching;
  o.steps_per_rev = 720;
  const FlightResult tm = analyse_flight(r, f, o);
  ASSERT_TRUE(tm.converged);
  const double T = hb.perf.thrust_N;
  const PointHarmonic& a = hb.vibration->points[0].harmonics[0];
  const PointHarmonic& b = tm.vibration->points[0].harmonics[0];
  double dz = 0.0;
  for (int c = 0; c < 3; ++c)
    dz = std::max(dz, std::hypot(a.accel_g[c].cos - b.accel_g[c].cos, a.accel_g[c].sin - b.accel_g[c].sin));
  std::printf(
      "HB against TM (720 steps, %d revolutions): hub loads %.2e T apart, 4/rev pilot seat z %.4f g (HB) %.4f g (TM), %.2e g "
      "apart\n",
      tm.iterations, hub_difference(hb, tm) / T, a.accel_g[2].amplitude(), b.accel_g[2].amplitude(), dz);
  // Each method has its own discretisation error, and both converge to one answer: the march's 4/rev
  // pilot-seat acceleration is 0.1480, 0.1462, 0.1458 g at 360, 720, 1440 steps (second order, to
  // 0.1457 g), the harmonic balance's 0.1467 and 0.1455 g with 10 and 16 harmonics (measured; the
  // uncoupled rotor's hub loads differ between the methods by 5e-5 T with 10 harmonics, 2e-5 T with
  // 16). Measured here: 3.6e-5 T and 0.8 % of the acceleration.
  EXPECT_LT(hub_difference(hb, tm), 6e-5 * T);
  EXPECT_LT(dz, 0.012 * a.accel_g[2].amplitude());
}

}  // namespace
}  // namespace cbm::dyn
