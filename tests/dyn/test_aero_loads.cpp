// Hub loads (VALIDATION.md D3) and blade-load consistency.
//  - The rotating-to-hub transform in the frames of FORMATS.md section 7, checked by its signs (a
//    radial pull of the blade at psi = 90 deg points along +y of the hub, a lead-direction force there
//    along -x) and by the harmonic rule, with the pN harmonics against their closed form derived from
//    F = FX + i FY = sum_m exp(i psi_m) (ftx + i fty)(psi_m): writing ftx = sum a_n cos n psi + b_n
//    sin n psi, fty = sum c_n cos + d_n sin, only k = pN survive, with
//      FX_kc = N/2 [(a_{k-1} + d_{k-1}) + (a_{k+1} - d_{k+1})],  FX_ks = N/2 [(b_{k-1} - c_{k-1}) + (b_{k+1} + c_{k+1})]
//      FY_kc = N/2 [(c_{k-1} - b_{k-1}) + (c_{k+1} + b_{k+1})],  FY_ks = N/2 [(a_{k-1} + d_{k-1}) - (a_{k+1} - d_{k+1})]
//    (a_{-1} = ... = 0) and FZ_k = N ftz_k, moments alike.
//  - In a trimmed-free flight of N identical blades: the non-pN hub harmonics vanish to round-off, the
//    force-summation hub thrust and torque equal the means of the aerodynamic loads (the inertial loads
//    have zero mean), and a flap hinge with no spring carries no flap moment.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "aero_rotors.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/aero/hub_loads.hpp"
#include "cbm/error.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::dyn {
namespace {

using namespace cbm::aero;
using test::AeroRotor;
using test::analyse_flight;
using test::analyse_hover;
using test::solidity;

TEST(HubLoads, SignsInTheFramesOfFormats) {
  // One blade at psi = 90 deg: its x (radial) is the hub's +y, its y (toward the leading edge) the hub's -x.
  Vector6d radial = Vector6d::Zero(), lead = Vector6d::Zero(), flapm = Vector6d::Zero();
  radial(0) = 1.0;
  lead(1) = 1.0;
  flapm(3) = 1.0;  // moment about the blade's radial axis
  const Vector6d a = to_hub_frame(radial, kPi / 2), b = to_hub_frame(lead, kPi / 2), c = to_hub_frame(flapm, kPi / 2);
  EXPECT_NEAR(a(1), 1.0, 1e-15);
  EXPECT_NEAR(a(0), 0.0, 1e-15);
  EXPECT_NEAR(b(0), -1.0, 1e-15);
  EXPECT_NEAR(c(4), 1.0, 1e-15);
  // At psi = 0 the frames coincide.
  EXPECT_NEAR((to_hub_frame(lead, 0.0) - lead).norm(), 0.0, 1e-15);
  // Clockwise mirror: FY, MX, MZ change sign.
  Vector6d h;
  h << 1, 2, 3, 4, 5, 6;
  Vector6d m;
  m << 1, -2, 3, -4, 5, -6;
  EXPECT_EQ(mirror_lateral(h), m);
}

TEST(HubLoads, OnlyMultiplesOfNReachTheHub) {
  const int N = 4, K = 96, nmax = 11;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Rotating harmonics per component: cos[c][n], sin[c][n].
  double cs[6][nmax + 1], sn[6][nmax + 1];
  for (int c = 0; c < 6; ++c)
    for (int n = 0; n <= nmax; ++n) cs[c][n] = u(gen), sn[c][n] = n ? u(gen) : 0.0;
  std::vector<Vector6d> rot(K);
  for (int k = 0; k < K; ++k) {
    const double psi = 2 * kPi * k / K;
    for (int c = 0; c < 6; ++c) {
      double v = 0;
      for (int n = 0; n <= nmax; ++n) v += cs[c][n] * std::cos(n * psi) + sn[c][n] * std::sin(n * psi);
      rot[static_cast<std::size_t>(k)](c) = v;
    }
  }
  const std::vector<Vector6d> hub = hub_loads_fixed(rot, N);
  auto harm = [&](int c, int n, bool sine) {
    double v = 0;
    for (int k = 0; k < K; ++k) {
      const double psi = 2 * kPi * k / K, w = n == 0 ? 1.0 / K : 2.0 / K;
      v += w * hub[static_cast<std::size_t>(k)](c) * (sine ? std::sin(n * psi) : std::cos(n * psi));
    }
    return v;
  };
  auto A = [&](int c, int n) { return n >= 0 && n <= nmax ? cs[c][n] : 0.0; };
  auto B = [&](int c, int n) { return n >= 1 && n <= nmax ? sn[c][n] : 0.0; };
  for (int n = 0; n <= 10; ++n) {
    if (n % N != 0) {
      for (int c = 0; c < 6; ++c) {
        EXPECT_NEAR(harm(c, n, false), 0.0, 1e-13) << "component " << c << " harmonic " << n;
        EXPECT_NEAR(harm(c, n, true), 0.0, 1e-13) << "component " << c << " harmonic " << n;
      }
      continue;
    }
    for (int pair : {0, 3}) {  // forces (0, 1) and moments (3, 4)
      const int x = pair, y = pair + 1;
      const double a1 = A(x, n - 1), b1 = B(x, n - 1), c1 = A(y, n - 1), d1 = B(y, n - 1);
      const double a2 = A(x, n + 1), b2 = B(x, n + 1), c2 = A(y, n + 1), d2 = B(y, n + 1);
      EXPECT_NEAR(harm(x, n, false), N / 2.0 * ((a1 + d1) + (a2 - d2)), 1e-12);
      EXPECT_NEAR(harm(y, n, false), N / 2.0 * ((c1 - b1) + (c2 + b2)), 1e-12);
      if (n > 0) {
        EXPECT_NEAR(harm(x, n, true), N / 2.0 * ((b1 - c1) + (b2 + c2)), 1e-12);
        EXPECT_NEAR(harm(y, n, true), N / 2.0 * ((a1 + d1) - (a2 - d2)), 1e-12);
      }
    }
    for (int z : {2, 5}) {
      EXPECT_NEAR(harm(z, n, false), N * A(z, n), 1e-12);
      if (n > 0) {
        EXPECT_NEAR(harm(z, n, true), N * B(z, n), 1e-12);
      }
    }
  }
}

TEST(HubLoads, ForwardFlightOfIdenticalBlades) {
  const AeroRotor r = test::flapping_rotor(8.0, -8.0, 0.03, 4, 0.25);
  FlightSpec f;
  f.mu = 0.25;
  f.trim.type = TrimType::None;
  f.trim.theta0_deg = 14, f.trim.theta1c_deg = 1.0, f.trim.theta1s_deg = -5.0;
  f.trim.controls_given = true;
  AeroelasticOptions o;
  o.elements = 20;
  o.modes = 1;
  // Outputs on the azimuths of the harmonic balance, so that the means of the force summation and of
  // the aerodynamic loads are the same quadrature (elsewhere they differ by the sampling error of
  // the nonlinear loads, ~1e-5 of the thrust here).
  o.time_points = o.output_points = 48;
  const FlightResult res = analyse_flight(r, f, o);
  ASSERT_TRUE(res.converged);
  const double T = res.perf.thrust_N, Q = res.perf.torque_Nm;
  for (std::size_t n = 1; n < res.hub_fixed.harmonics.size(); ++n) {
    if (n % 4 == 0) continue;
    for (std::size_t c = 0; c < 6; ++c)
      EXPECT_LT(res.hub_fixed.c[c].amplitude(n), 1e-10 * (c < 3 ? T : T * r.blade.radius)) << "harmonic " << n;
  }
  EXPECT_GT(T, 0.0);
  EXPECT_GT(res.hub_fixed.c[2].amplitude(4), 1e-4 * T);  // the 4/rev vertical load is there
  // Means by force summation (aero + inertia) equal the aerodynamic means.
  EXPECT_NEAR(res.hub_fixed.c[2].cos[0], T, 1e-9 * T);
  EXPECT_NEAR(-res.hub_fixed.c[5].cos[0], Q, 1e-8 * Q);
  // The flap hinge on the shaft carries no moment: flap moment about the hub centre ~ 0 against the
  // blade's thrust moment arm. Not to round-off: the force summation takes the inertial loads of the
  // exact (nonlinear) motion while the modal equations are linear about the coned state, so the
  // hinge moment keeps a part second order in the 1/rev flapping (measured 1.6e-3 at mu = 0.25).
  double worst = 0;
  for (const Vector6d& l : res.root_loads) {
    // Flap moment about the hinge axis (rotating y, normal to the blade in the rotor plane).
    worst = std::max(worst, std::abs(l(4)));
  }
  EXPECT_LT(worst, 5e-3 * T / 4 * r.blade.radius);
}

TEST(HubLoads, ClockwiseRotorIsTheMirrorImage) {
  // Same blade and controls: the blade quantities are equal, the lateral hub loads change sign.
  AeroRotor ccw = test::flapping_rotor(8.0, -8.0, 0.03, 4, 0.25);
  AeroRotor cw = ccw;
  cw.in.aero.clockwise = true;
  FlightSpec f;
  f.mu = 0.2;
  f.trim.type = TrimType::None;
  f.trim.theta0_deg = 12, f.trim.theta1s_deg = -4.0;
  f.trim.controls_given = true;
  AeroelasticOptions o;
  o.elements = 20;
  o.modes = 1;
  const FlightResult a = analyse_flight(ccw, f, o), b = analyse_flight(cw, f, o);
  EXPECT_DOUBLE_EQ(a.beta1s_deg, b.beta1s_deg);
  EXPECT_DOUBLE_EQ(a.perf.CT, b.perf.CT);
  for (std::size_t n = 0; n < a.hub_fixed.harmonics.size(); ++n)
    for (std::size_t c = 0; c < 6; ++c) {
      const double s = (c == 1 || c == 3 || c == 5) ? -1.0 : 1.0;
      EXPECT_DOUBLE_EQ(b.hub_fixed.c[c].cos[n], s * a.hub_fixed.c[c].cos[n]);
      EXPECT_DOUBLE_EQ(b.hub_fixed.c[c].sin[n], s * a.hub_fixed.c[c].sin[n]);
    }
  EXPECT_GT(std::abs(a.hub_fixed.c[3].cos[0]), 0.0);  // a mean roll moment that flips
}

FlightResult flight_with_stations(const AeroRotor& r, std::vector<double> stations, int elements) {
  FlightSpec f;
  f.mu = 0.2;
  f.shaft_deg = -3.0;
  f.trim.type = TrimType::None;
  f.trim.theta0_deg = 10.0, f.trim.theta1c_deg = 1.5, f.trim.theta1s_deg = -4.0;
  f.trim.controls_given = true;
  AeroelasticOptions o;
  o.elements = elements;
  o.output_points = 36;
  o.section_load_stations = std::move(stations);
  return analyse_flight(r, f, o);
}

}  // namespace

TEST(SectionLoads, AtTheRootTheyAreTheRootLoadsAndAtTheTipZero) {
  // Clamped rigid blade, hub radius 0, no built-in twist: the root section's axis point is the hub
  // centre and its axes are the rotating frame's turned about the span by the control pitch
  // theta(psi) = theta0 + theta1c cos psi + theta1s sin psi, so the section loads there are the root
  // loads (rotating frame) seen in those axes, azimuth by azimuth; nothing lies outboard of the tip.
  const AeroRotor r = test::clamped_rigid_rotor(0.3);
  const FlightResult res = flight_with_stations(r, {0.0, 1.0}, 10);
  ASSERT_TRUE(res.converged);
  ASSERT_EQ(res.station_loads.size(), 2u);
  EXPECT_DOUBLE_EQ(res.station_loads[0].r, 0.0);
  EXPECT_DOUBLE_EQ(res.station_loads[1].r, 1.0);
  ASSERT_EQ(res.station_loads[0].loads.size(), res.root_loads.size());
  const double T = res.perf.thrust_N, R = r.blade.radius;
  double F = 0.0;
  for (const Vector6d& l : res.root_loads) F = std::max(F, l.head<3>().norm());
  for (std::size_t k = 0; k < res.root_loads.size(); ++k) {
    const double psi = res.psi_deg[k] * std::numbers::pi / 180.0;
    const double theta = (10.0 + 1.5 * std::cos(psi) - 4.0 * std::sin(psi)) * std::numbers::pi / 180.0;
    const Eigen::Matrix3d E = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix();
    Vector6d root;
    root << E.transpose() * res.root_loads[k].head<3>(), E.transpose() * res.root_loads[k].tail<3>();
    const Vector6d& cut = res.station_loads[0].loads[k];
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR(cut(c), root(c), 1e-10 * (c < 3 ? F : F * R)) << "azimuth " << k << " component " << c;
    EXPECT_LT(res.station_loads[1].loads[k].norm(), 1e-12 * T);
  }
}

TEST(SectionLoads, PitchLinkCarriesThePropellerMoment) {
  // In vacuo at a collective theta0 on a soft pitch link kp, a rigid blade with chordwise and
  // flapwise rotary inertia i33, i22 [kg m] turns nose down to the pitch th where the link holds the
  // propeller moment (rigid-body mechanics, as SteadyState.PropellerMomentFlattensAPitchedBladeOnItsPitchLink):
  //   kp (theta0 - th) = Omega^2 (i33 - i22) L sin th cos th,
  // and the link's moment on the blade is that, nose up, at every azimuth.
  AeroRotor r = test::offset_rotor(8.0, 0.0, 0.05, InflowKind::Uniform, 3);
  r.in.aero.air.density = 1e-12;  // [kg/m^3]
  const double R = r.blade.radius, L = R - r.blade.hub_radius;
  const double Omega = r.nominal_rpm * 2.0 * std::numbers::pi / 60.0, theta0 = 15.0 * std::numbers::pi / 180.0;
  test::Uniform u;
  u.m = 10.0;
  u.i33 = 0.4;
  u.i22 = 0.02;
  for (auto& st : r.blade.stations) st.mass = test::mass(u);
  const double kp = 0.5 * (u.i33 - u.i22) * L * Omega * Omega;  // [N m/rad]: soft, a large deflection
  r.blade.root.pitch_link_stiffness = kp;
  FlightSpec f;
  f.mu = 0.0;
  f.trim.type = TrimType::None;
  f.trim.theta0_deg = 15.0;
  f.trim.controls_given = true;
  AeroelasticOptions o;
  o.elements = 8;
  o.output_points = 12;
  const FlightResult res = analyse_flight(r, f, o);
  ASSERT_TRUE(res.converged);
  double th = theta0;
  for (int i = 0; i < 50; ++i) {
    const double w2 = Omega * Omega, g = kp * (theta0 - th) - w2 * (u.i33 - u.i22) * L * std::sin(th) * std::cos(th);
    th -= g / (-kp - w2 * (u.i33 - u.i22) * L * std::cos(2 * th));
  }
  const double expected = kp * (theta0 - th);  // [N m], nose up on the blade
  std::printf("pitch link: %.6g N m at psi 0 (closed form %.6g), blade pitch %.3f deg of 15\n", res.pitch_link_moment_Nm[0],
              expected, th * 180.0 / std::numbers::pi);
  ASSERT_EQ(res.pitch_link_moment_Nm.size(), res.psi_deg.size());
  for (const double m : res.pitch_link_moment_Nm) EXPECT_NEAR(m, expected, 1e-4 * expected);
}

TEST(SectionLoads, ContinuousAcrossElementBoundaries) {
  // Each side of an element boundary the section comes from a different element's shape functions
  // (its end node, the next one's start node); the loads must agree, and with the cut there.
  const AeroRotor r = test::elastic_rotor();
  const int elements = 20;
  // Uniform mesh from the hinges at the root: boundary k at k L / 20. The output r/R 0.5 is a cut
  // position only by accident, so use boundaries directly.
  std::vector<double> st;
  const double d = 1e-9;
  for (int k : {3, 10, 17}) {
    st.push_back(k / 20.0 - d);
    st.push_back(k / 20.0 + d);
  }
  const FlightResult res = flight_with_stations(r, st, elements);
  ASSERT_TRUE(res.converged);
  double scale_f = 0.0, scale_m = 0.0;
  for (const Vector6d& l : res.station_loads[0].loads) {
    scale_f = std::max(scale_f, l.head<3>().norm());
    scale_m = std::max(scale_m, l.tail<3>().norm());
  }
  for (std::size_t i = 0; i < st.size(); i += 2)
    for (std::size_t k = 0; k < res.station_loads[i].loads.size(); ++k) {
      const Vector6d a = res.station_loads[i].loads[k], b = res.station_loads[i + 1].loads[k];
      EXPECT_LT((a - b).head<3>().norm(), 1e-6 * scale_f) << "boundary at " << st[i] << " azimuth " << k;
      EXPECT_LT((a - b).tail<3>().norm(), 1e-6 * scale_m) << "boundary at " << st[i] << " azimuth " << k;
    }
}

TEST(SectionLoads, StationsOffTheBladeAreRefused) {
  const AeroRotor r = test::clamped_rigid_rotor(0.3);
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    try {
      flight_with_stations(r, {0.5, bad}, 6);
      ADD_FAILURE() << "accepted station " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("section_load_stations"), std::string::npos) << e.what();
    }
  }
}

}  // namespace cbm::dyn
