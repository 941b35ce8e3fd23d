// Hover and forward flight: the model set-up, the linearisation updates, trim, and the outputs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <numbers>

#include <fmt/format.h>

#include "blade_loads.hpp"
#include "numerics.hpp"
#include "cbm/core/constants.hpp"
#include "cbm/core/fourier.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/error.hpp"
#include "flight_context.hpp"
#include "periodic.hpp"
#include "setup.hpp"
#include "time_march.hpp"
#include "unsteady_sections.hpp"

namespace cbm::dyn {
namespace {
// Floor of the thrust coefficient in the momentum estimates of the first controls: a rotor at zero
// thrust still gets a finite inflow to start Newton from (the answer does not depend on it) [-].
constexpr double kEstimateCtFloor = 1e-6;
// A hover collective's first thrust guess, at least this (the inflow equations are singular at 0) [-].
constexpr double kHoverCtGuessFloor = 1e-4;
// The sections' response need repeat from one revolution to the next only to a hundredth of the
// change the delta-airloads iteration still makes in the increments [-].
constexpr double kSectionPeriodicity = 1e-2;
}  // namespace

const char* to_string(PeriodicMethod m) { return m == PeriodicMethod::HarmonicBalance ? "harmonic_balance" : "time_marching"; }

const char* to_string(TrimType t) {
  switch (t) {
    case TrimType::None: return "none";
    case TrimType::WindTunnel: return "wind_tunnel";
    case TrimType::Moments: return "moments";
    case TrimType::Propulsive: return "propulsive";
  }
  return "none";
}

double HarmonicSet::amplitude(std::size_t n) const { return std::hypot(cos.at(n), sin.at(n)); }

Track track(const FlightResult& f) {
  const std::vector<double>& z = f.tracking_tip_flap_m;
  Track t;
  if (z.empty()) return t;
  for (const double v : z) t.mean_m += v / static_cast<double>(z.size());
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
  t.split_m = *hi - *lo;
  return t;
}

namespace {

using namespace detail;

/// Harmonics 0..nmax of samples taken at psi_k = 2 pi k / K (libcore's, as the output type).
HarmonicSet harmonics_of(const std::vector<double>& v, int nmax) {
  Harmonics h = cbm::harmonics_of(v, nmax);
  return {std::move(h.cos), std::move(h.sin)};
}

/// d^2 eta / dpsi^2 of blade b of a solution at psi (blade 0's azimuth).
Eigen::VectorXd second_derivative(const PeriodicProblem& pb, const PeriodicSolution& s, double psi, int blade = 0) {
  const FourierBasis& b = pb.basis();
  Eigen::VectorXd c(b.size());
  c(0) = 0.0;
  for (int i = 1; i < b.size(); i += 2) {
    const double k = b.harmonic_of(i);
    c(i) = -k * k * std::cos(k * psi);
    c(i + 1) = -k * k * std::sin(k * psi);
  }
  return pb.modal(s, blade) * c;
}

/// Mean nodal aerodynamic loads of blade k of a solution over the revolution (free DOFs) [N, N m].
Eigen::VectorXd mean_aero_loads(const PeriodicProblem& pb, const PeriodicSolution& s, int k) {
  const BladeAero& b = pb.blade(k);
  const BeamSystem& sys = *b.sys;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(sys.dofs);
  const int nt = pb.basis().samples();
  for (int j = 0; j < nt; ++j) {
    const InstantState st = pb.instant(s, j, k);
    const std::vector<StationLoads> l = station_results(b, st);
    for (std::size_t i = 0; i < l.size(); ++i) {
      const AeroStation& a = (*b.stations)[i];
      for (int k = 0; k < 18; ++k) {
        const int d = a.dofs[static_cast<std::size_t>(k)];
        if (d < 0) continue;
        const double N = a.N[static_cast<std::size_t>(k / 6)];
        const int c = k % 6;
        F(d) += a.ds * N * (c < 3 ? l[i].force(c) : l[i].moment_gen(c - 3)) / nt;
      }
    }
  }
  return F;
}

/// Modal harmonics E of one blade on `m_old` expressed in the basis of `m_new` (same harmonics); c
/// the blade's controls (its pitch offset included).
Eigen::MatrixXd reproject(const ModalModel& m_old, const ModalModel& m_new, const Eigen::MatrixXd& E, const Controls& c) {
  const Eigen::MatrixXd P = m_new.Phi.transpose() * m_new.M;  // M-orthogonal projection
  // Total state harmonics: q_s (mean) + Psi dtheta + Phi E, with dtheta = controls - collective of the point.
  Eigen::MatrixXd Q = m_old.Phi * E;
  Q.col(0) += m_old.steady.q - m_new.steady.q;
  const double d0_old = c.theta0 - m_old.collective;
  const double d0_new = c.theta0 - m_new.collective;
  Q.col(0) += m_old.Psi * d0_old - m_new.Psi * d0_new;
  if (Q.cols() >= 3) {
    Q.col(1) += (m_old.Psi - m_new.Psi) * c.theta1c;
    Q.col(2) += (m_old.Psi - m_new.Psi) * c.theta1s;
  }
  return P * Q;
}

}  // namespace

double solidity(const RotorModel& rotor, const aero::RotorAero& aero) {
  return rotor.blades * aero.lifting_line.chord_m.at(0.75) / (std::numbers::pi * rotor.blade.radius);
}

namespace detail {

/// Everything of a rotor that does not change with the flight condition.
AeroSetup::AeroSetup(const RotorModel& rotor, const AeroelasticInputs& in, const AeroelasticOptions& opt)
    : blade(aero_blade(rotor.blade)), inflow(in.aero.inflow, rotor.blades) {
  aero = &in.aero;
  validate_differences(rotor, rotor.name);
  if (!rotor.differences.empty()) {
    if (in.aero.inflow.kind == InflowKind::VortexWake)
      throw InputError(rotor.name, "blade_differences", "dissimilar blades are not coupled to the vortex_wake inflow");
    for (int k = 0; k < rotor.blades; ++k) {
      dissimilar.push_back(aero_blade(blade_of(rotor, k)));
      pitch_offsets.push_back(difference_of(rotor, k).pitch_offset_deg * kDeg);
    }
  }
  if (!(std::isfinite(in.gravity) && in.gravity >= 0.0))
    throw InputError(rotor.name, "gravity", fmt::format("{} m/s^2: must be a finite value >= 0", in.gravity));
  gravity = in.gravity;
  for (const double st : opt.section_load_stations)
    if (!(st >= 0.0 && st <= 1.0))
      throw InputError(rotor.name, "section_load_stations",
                       fmt::format("{} is not a normalised arc length along the blade (0 root .. 1 tip)", st));
  blades = rotor.blades;
  omega = rotor.nominal_rpm * 2.0 * std::numbers::pi / 60.0;
  {
    const BeamSystem sys = build_beam_system(blade, {opt.elements});
    if (make_stations(sys, blade, aero->lifting_line, opt.aero_points).empty())
      throw InputError(rotor.name, "aero.root_cutout", "leaves no lifting span on the blade");
  }
  if (opt.coupled) {
    if (in.aero.inflow.kind == InflowKind::VortexWake)
      throw InputError(rotor.name, "--coupled",
                       "the airframe is not coupled to the vortex_wake inflow (use a momentum or finite-state model)");
    double mass = 0.0;
    for (int k = 0; k < solved_blades(); ++k) mass += beam_mass(build_beam_system(blade_model(k), {opt.elements}));
    if (dissimilar.empty()) mass *= rotor.blades;
    airframe = coupled_airframe(rotor.name, in, mass, opt.coupled_aerodynamics, &warnings);
  }
  env.omega = omega;
  env.radius = blade.radius;
  env.density = aero->air.density;
  env.speed_of_sound = aero->air.speed_of_sound;
  env.blades = rotor.blades;
  env.tip_loss = aero->lifting_line.tip_loss;
  wake = make_wake_coupling(rotor, in.aero, omega);
  if (wake) env.tip_loss = TipLoss::None;  // the wake's trailed vorticity is the tip loss
  env.airfoils = &aero->lifting_line.airfoils;
  const double OR = omega * blade.radius;
  thrust_scale = env.density * std::numbers::pi * blade.radius * blade.radius * OR * OR;
  const double e = blade.root.type == RootType::Articulated ? blade.root.flap_hinge : blade.hub_radius;
  flap_span = blade.radius - e;
  modal_options.modes = opt.modes;
}

BladeModel aero_blade(const BladeModel& b) {
  BladeModel out = b;
  if (!out.root.pitch_link_stiffness) {
    // A rigid control system: a pitch link stiff against the blade's torsion (1e4 times the largest
    // GJ / L), so the control pitch has a DOF to act on; its pitch mode lies far above the modes kept
    // and the static response to the controls is carried by the constraint mode (modal_model.hpp).
    double gj = 0.0;
    for (const Station& s : b.stations) gj = std::max(gj, s.stiffness(3, 3));
    out.root.pitch_link_stiffness = 1e4 * gj / (b.radius - b.hub_radius);
  }
  return out;
}

}  // namespace detail

namespace {

/// The beam model at one collective, its linearisation and the aerodynamic evaluation tied to it.
struct Linearised {
  BladeModel blade;
  BeamSystem sys;
  std::vector<AeroStation> stations;
  ModalModel modal;
  StationModes at;
  BladeAero aero;
};

/// Beam model with the collective `theta0` [rad] built in, linearised about its steady state under the
/// dead loads: the mean aerodynamic loads of a previous solution (none if empty) and the mean weight at
/// the shaft angle `shaft` [rad] (down the shaft, g cos alpha_s).
std::unique_ptr<Linearised> linearise(const AeroSetup& su, const AeroelasticOptions& opt, double theta0,
                                      const Eigen::VectorXd& dead, const SteadyState* start, double V, double shaft, int k = 0) {
  auto l = std::make_unique<Linearised>();
  l->blade = su.blade_model(k);
  l->blade.collective_deg = (theta0 + su.pitch_offset(k)) / kDeg;  // the blade's own collective
  l->sys = build_beam_system(l->blade, {opt.elements});
  l->stations = make_stations(l->sys, l->blade, su.aero->lifting_line, opt.aero_points);
  SteadyLoads loads;
  if (dead.size() == l->sys.dofs) loads.dead = dead;
  if (su.gravity != 0.0) {
    const Eigen::VectorXd weight = l->sys.M * translation_field(l->sys, Vector3d(0.0, 0.0, -su.gravity * std::cos(shaft)));
    loads.dead = loads.dead.size() ? Eigen::VectorXd(loads.dead + weight) : weight;
  }
  const SteadyState* st = start && start->q.size() == l->sys.dofs ? start : nullptr;
  l->modal = build_modal_model(l->sys, su.omega, loads, su.modal_options, st);
  l->at = station_modes(l->sys, l->stations, l->modal);
  l->aero.sys = &l->sys;
  l->aero.modal = &l->modal;
  l->aero.at = &l->at;
  l->aero.stations = &l->stations;
  l->aero.inflow = &su.inflow;
  if (su.wake) l->aero.inflow_field = su.wake->field();
  l->aero.env = su.env;
  l->aero.env.V = V;
  l->aero.thrust_scale = su.thrust_scale;
  l->aero.gravity = su.gravity;
  l->aero.pitch_offset = su.pitch_offset(k);
  return l;
}

/// Thrust coefficient of a collective by blade-element momentum theory (uniform inflow, linear lift
/// a = 5.73, small angles): CT/sigma = a/2 (theta75 (1/3 + mu^2/2) - lambda/2) with lambda from momentum.
double estimate_ct(const AeroSetup& su, double theta0, double mu) {
  const double sigma = su.blades * su.aero->lifting_line.chord_m.at(0.75) / (std::numbers::pi * su.blade.radius);
  const double a = 5.73;
  const double tw75 = su.aero->lifting_line.twist_deg.empty() ? 0.0 : su.aero->lifting_line.twist_deg.at(0.75) * kDeg;
  const double th75 = theta0 + tw75;
  double ct = 0.005;
  for (int i = 0; i < 60; ++i) {
    const double lam = std::sqrt(std::max(std::abs(ct), kEstimateCtFloor) / 2.0);
    ct = 0.5 * (ct + sigma * a / 2.0 * (th75 * (1.0 / 3.0 + mu * mu / 2.0) - lam / 2.0));
  }
  return ct;
}

/// First estimate of the controls from the rigid blade with uniform inflow (VALIDATION.md D1 with
/// the hinge on the shaft): enough for Newton to start from [rad].
Controls estimate_controls(const AeroSetup& su, double ct, double mu, double shaft) {
  const double sigma = su.blades * su.aero->lifting_line.chord_m.at(0.75) / (std::numbers::pi * su.blade.radius);
  const double a = 5.73;
  const double lam_free = -mu * std::tan(shaft);
  double lam = lam_free + std::sqrt(std::max(ct, kEstimateCtFloor) / 2.0);
  for (int i = 0; i < 50; ++i) lam = lam_free + ct / (2.0 * std::sqrt(mu * mu + lam * lam));
  const double th75 = (2.0 * ct / (sigma * a) + lam / 2.0) / (1.0 / 3.0 + mu * mu / 2.0);
  const double tw75 = su.aero->lifting_line.twist_deg.empty() ? 0.0 : su.aero->lifting_line.twist_deg.at(0.75) * kDeg;
  Controls c;
  c.theta0 = th75 - tw75;
  c.theta1s = -(8.0 / 3.0) * mu * (th75 - 0.75 * lam) / (1.0 + 1.5 * mu * mu);
  c.shaft = shaft;
  return c;
}

/// Secant pairs of the delta-airloads iteration: changes of the increments and of their residual.
struct Secants {
  std::vector<Eigen::VectorXd> dx, df;
};

/// True when every secant pair has n entries (none: true).
bool fits(const Secants& sec, Eigen::Index n) {
  if (sec.dx.size() != sec.df.size()) return false;
  for (std::size_t k = 0; k < sec.dx.size(); ++k)
    if (sec.dx[k].size() != n || sec.df[k].size() != n) return false;
  return true;
}

/// How the delta-airloads iteration of the unsteady sections ended.
struct UnsteadyOutcome {
  int iterations = 0;   // periodic solutions with the sections' increments
  double change = 0.0;  // last change of the increments between two of them [-]
  bool settled = true;  // change within the tolerance (and every station's response periodic)
  Secants secants;      // the iteration's last secant pairs
};

/// The blades of one condition linearised: one, or one per blade (dissimilar blades).
using Linearisation = std::vector<std::unique_ptr<Linearised>>;

struct Solved {
  Linearisation lin;
  std::unique_ptr<PeriodicProblem> problem;
  PeriodicSolution sol;
  std::vector<Eigen::VectorXd> mean_aero;  // per blade: mean aerodynamic nodal loads of the linearisation point
  UnsteadyOutcome unsteady;
};

/// Every solved blade linearised at the collective theta0 [rad] (each with its pitch offset), about
/// the dead loads `dead` (per blade; none if empty) from the steady states of `start` (may be null).
/// One set of dead loads or one start for several blades (an identical-blade solution) serves each.
Linearisation linearise_all(const AeroSetup& su, const AeroelasticOptions& opt, double theta0,
                            const std::vector<Eigen::VectorXd>& dead, const Linearisation* start, double V, double shaft) {
  Linearisation out;
  const Eigen::VectorXd none;
  for (int k = 0; k < su.solved_blades(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const std::size_t ks = start && start->size() == 1 ? 0 : kk, kd = dead.size() == 1 ? 0 : kk;
    const SteadyState* st = start && ks < start->size() ? &(*start)[ks]->modal.steady : nullptr;
    out.push_back(linearise(su, opt, theta0, kd < dead.size() ? dead[kd] : none, st, V, shaft, k));
  }
  return out;
}

/// The periodic problem of the linearised blades, on the coupled airframe when there is one and
/// `airframe` asks for it (false: the hub held, as an uncoupled flight).
std::unique_ptr<PeriodicProblem> make_problem(const AeroSetup& su, const Linearisation& lin, const TrimProblem& trim,
                                              const PeriodicOptions& po, bool airframe = true) {
  std::vector<BladeAero> aero;
  for (const auto& l : lin) aero.push_back(l->aero);
  auto pb = std::make_unique<PeriodicProblem>(std::move(aero), su.blades, trim, po);
  if (su.airframe && airframe) pb->set_airframe(su.airframe->coupling);
  return pb;
}

/// A solution of the blades linearised as `from` expressed on the linearisation `to`.
PeriodicSolution reproject(const Linearisation& from, const Linearisation& to, const PeriodicProblem& pb_to, PeriodicSolution s) {
  for (std::size_t k = 0; k < to.size(); ++k) {
    Eigen::MatrixXd& E = k == 0 ? s.E : s.E_rest[k - 1];
    E = reproject(from[k]->modal, to[k]->modal, E, blade_controls(s.c, pb_to.blade(static_cast<int>(k))));
  }
  return s;
}

/// The identical-blade solution `nominal` (blade 0 standing for every blade) as the start of the
/// dissimilar blades' problem `pb` on the linearisations `to`: blade b at blade 0's azimuth psi is
/// blade 0 at psi + 2 pi b / N, on its own modes; the inflow's and the airframe's harmonics (multiples
/// of N there) sampled onto all of them.
PeriodicSolution replicate(const Solved& nominal, const Linearisation& to, const PeriodicProblem& pb) {
  const PeriodicProblem& p0 = *nominal.problem;
  const PeriodicSolution& s0 = nominal.sol;
  PeriodicSolution s = pb.initial(s0.c, 0.0);
  const FourierBasis& f = pb.basis();
  const int nt = f.samples(), N = pb.blades();
  // Coefficients in `to_basis` of the series with coefficients C in `from`, read at psi + phi [rad].
  auto resample = [nt, &f](const Eigen::MatrixXd& C, const FourierBasis& from, const FourierBasis& to_basis, double phi) {
    Eigen::MatrixXd B(nt, from.size());
    for (int j = 0; j < nt; ++j) B.row(j) = from.basis_at(f.psi(j) + phi);
    return Eigen::MatrixXd(C * B.transpose() * to_basis.P().transpose());
  };
  for (int b = 0; b < N; ++b) {
    const auto bb = static_cast<std::size_t>(b);
    const Eigen::MatrixXd E = reproject(nominal.lin[0]->modal, to[bb]->modal, s0.E, blade_controls(s0.c, pb.blade(b)));
    (b == 0 ? s.E : s.E_rest[bb - 1]) = resample(E, p0.basis(), f, 2.0 * std::numbers::pi * b / N);
  }
  s.X = resample(s0.X, p0.inflow_basis(), pb.inflow_basis(), 0.0);
  if (s.A.size() && s0.A.rows() == s.A.rows()) s.A = resample(s0.A, p0.airframe_basis(), pb.airframe_basis(), 0.0);
  return s;
}

/// The mean aerodynamic loads of every solved blade.
std::vector<Eigen::VectorXd> mean_aero_loads(const PeriodicProblem& pb, const PeriodicSolution& s) {
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < (pb.dissimilar() ? pb.blades() : 1); ++k) out.push_back(mean_aero_loads(pb, s, k));
  return out;
}

/// Azimuths of the sections' periodic response: a multiple of the harmonic balance's grid (nt) and
/// of K (the output azimuths, or 1), at least opt.unsteady_points.
int response_points(const AeroelasticOptions& opt, int nt, int K) {
  const int l = std::lcm(nt, K);
  return l * std::max(1, (opt.unsteady_points + l - 1) / l);
}

/// The increments as one vector (grid point, station, cl/cd/cm) and back.
Eigen::VectorXd flatten(const std::vector<std::vector<AirfoilCoefficients>>& d) {
  std::size_t n = 0;
  for (const auto& row : d) n += 3 * row.size();
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  Eigen::Index k = 0;
  for (const auto& row : d)
    for (const AirfoilCoefficients& c : row) v(k++) = c.cl, v(k++) = c.cd, v(k++) = c.cm;
  return v;
}
std::vector<std::vector<AirfoilCoefficients>> unflatten(const Eigen::VectorXd& v, std::size_t points, std::size_t stations) {
  std::vector<std::vector<AirfoilCoefficients>> d(points, std::vector<AirfoilCoefficients>(stations));
  Eigen::Index k = 0;
  for (auto& row : d)
    for (AirfoilCoefficients& c : row) c.cl = v(k++), c.cd = v(k++), c.cm = v(k++);
  return d;
}

/// The delta-airloads iteration (unsteady_sections.hpp): the periodic solution with the increments of
/// the sections' periodic response to it frozen, again until the increments settle. The plain
/// iteration d <- G(d) diverges where a lightly damped mode (an undamped lag mode) answers the
/// increments' phase lag, which the quasi-steady Jacobian does not see; Anderson acceleration (a
/// secant method on the last kAndersonDepth secant pairs, Walker & Ni 2011) converges it. `seed`:
/// secant pairs of a neighbouring problem's iteration (same unknowns), in place of none at the start:
/// the first steps are then secant steps instead of the plain iteration's.
PeriodicSolution solve_unsteady(UnsteadySections& us, PeriodicProblem& pb, PeriodicSolution s, int points,
                                const AeroelasticOptions& opt, UnsteadyOutcome& out, const Secants* seed = nullptr) {
  constexpr std::size_t kAndersonDepth = 10;
  constexpr double kMixing = 0.7;  // share of the new residual taken in each step [-]
  const int nt = pb.basis().samples();
  const std::size_t ns = pb.blade().stations->size();
  Eigen::VectorXd x = pb.coefficient_increments().empty() ? Eigen::VectorXd() : flatten(pb.coefficient_increments());
  Eigen::VectorXd x_last, f_last;  // the previous iterate and its residual G(x) - x
  out = {};
  out.settled = false;
  out.change = INFINITY;
  Secants& sec = out.secants;
  if (seed) sec = *seed;
  for (int it = 0; it < opt.unsteady_iterations && s.converged; ++it) {
    // The sections need not repeat more finely than the increments will change this iteration.
    const UnsteadySections::Periodic per = us.periodic(pb, s, points, kSectionPeriodicity * out.change);
    const Eigen::VectorXd g = flatten(UnsteadySections::increments(per, points / nt));
    if (x.size() != g.size()) x = Eigen::VectorXd::Zero(g.size());
    const Eigen::VectorXd f = g - x;
    out.change = f.cwiseAbs().maxCoeff();
    if (it == 0 && !fits(sec, f.size())) sec = {};  // a seed that does not fit (later pairs are this size)
    if (x_last.size()) {
      sec.dx.push_back(x - x_last);
      sec.df.push_back(f - f_last);
      if (sec.dx.size() > kAndersonDepth) sec.dx.erase(sec.dx.begin()), sec.df.erase(sec.df.begin());
    }
    if (out.change <= opt.unsteady_tolerance && per.converged) {
      out.settled = true;  // s was solved with increments this close to its own
      break;
    }
    x_last = x, f_last = f;
    Eigen::VectorXd next = x + kMixing * f;
    if (const auto m = static_cast<Eigen::Index>(sec.dx.size()); m > 0) {
      Eigen::MatrixXd dF(f.size(), m), dX(f.size(), m);
      for (Eigen::Index k = 0; k < m; ++k) {
        dF.col(k) = sec.df[static_cast<std::size_t>(k)];
        dX.col(k) = sec.dx[static_cast<std::size_t>(k)];
      }
      const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(f);
      next = x + kMixing * f - (dX + kMixing * dF) * gamma;
    }
    x = next;
    pb.set_coefficient_increments(unflatten(x, static_cast<std::size_t>(nt * (pb.dissimilar() ? pb.blades() : 1)), ns));
    s = pb.solve(s, true);
    ++out.iterations;
  }
  return s;
}

/// True when increments have one row per grid azimuth and one entry per station.
bool fits(const std::vector<std::vector<AirfoilCoefficients>>& d, int grid, std::size_t stations) {
  if (d.size() != static_cast<std::size_t>(grid)) return false;
  return std::all_of(d.begin(), d.end(), [&](const auto& row) { return row.size() == stations; });
}

/// Solves one condition with the linearisation updates.
Solved solve_condition(const AeroSetup& su, const AeroelasticOptions& opt, const TrimProblem& trim, const PeriodicOptions& po,
                       Controls c0, double V, double ct_guess, const Solved* warm, UnsteadySections* us = nullptr, int points = 0,
                       const FlightStart* start = nullptr) {
  Solved out;
  out.lin = linearise_all(su, opt, c0.theta0, warm ? warm->mean_aero : std::vector<Eigen::VectorXd>{},
                          warm ? &warm->lin : nullptr, V, c0.shaft);
  out.problem = make_problem(su, out.lin, trim, po);
  // A neighbour's increments (FlightStart) from the first solution on: its mean loads then give the
  // linearisation points at once, where the quasi-steady ones would be corrected only at the end.
  if (us && us->active() && start && fits(start->increments, out.problem->basis().samples() * su.solved_blades(), us->size()))
    out.problem->set_coefficient_increments(start->increments);
  PeriodicSolution s = out.problem->initial(c0, ct_guess);
  // From an identical-blade solution (solve_dissimilar, quasi-steady): its first solution, replicated.
  const bool from_nominal = warm && warm->lin.size() == 1 && out.lin.size() > 1;
  if (from_nominal) {
    s = replicate(*warm, out.lin, *out.problem);  // identical blades' solution for dissimilar ones
  } else if (warm && warm->sol.E.cols() == s.E.cols() && warm->sol.X.rows() == s.X.rows() && warm->sol.X.cols() == s.X.cols()) {
    // The blade response from the neighbouring solution; the inflow afresh from momentum theory at
    // this condition's thrust estimate (near zero thrust the inflow equations are singular, and a
    // neighbour there is no start for a loaded rotor).
    const Eigen::MatrixXd X = s.X;
    PeriodicSolution w = warm->sol;
    w.c = c0;
    s = reproject(warm->lin, out.lin, *out.problem, w);
    s.c = c0;
    s.X = X;
  }
  if (su.airframe && !warm) {
    // A coupled flight from scratch: Newton from the rotor at rest on a resting airframe needs twice
    // the Jacobians of the uncoupled start (backtracking while the hub's motion grows); from the
    // uncoupled solution the airframe's feedback is a small correction.
    const auto held = make_problem(su, out.lin, trim, po, false);
    held->set_coefficient_increments(out.problem->coefficient_increments());
    const PeriodicSolution h = held->solve(held->initial(s.c, ct_guess));
    if (h.converged) s.E = h.E, s.E_rest = h.E_rest, s.X = h.X, s.c = h.c;
  }
  s = out.problem->solve(s);
  auto relinearise = [&](PeriodicSolution from) {
    out.mean_aero = mean_aero_loads(*out.problem, from);  // with the unsteady increments when there are any
    Linearisation lin = linearise_all(su, opt, from.c.theta0, out.mean_aero, &out.lin, V, from.c.shaft);
    auto pb = make_problem(su, lin, trim, po);
    // The increments belong to azimuths and stations, not to the linearisation: they carry over.
    pb->set_coefficient_increments(out.problem->coefficient_increments());
    PeriodicSolution s1 = reproject(out.lin, lin, *pb, from);
    s1 = pb->solve(s1);
    out.lin = std::move(lin);
    out.problem = std::move(pb);
    return s1;
  };
  // From an identical-blade solution this linearisation is the first update: the nominal blades made
  // the first solution.
  const int updates = from_nominal ? std::max(0, opt.relinearisations - 1) : opt.relinearisations;
  for (int k = 0; k < updates && s.converged; ++k) s = relinearise(s);
  if (su.wake && s.converged) {
    // The wake's outer iteration (wake_inflow.hpp), then once more about the mean loads with its field.
    const bool again = opt.relinearisations > 0;
    s = su.wake->couple(*out.problem, s, again ? detail::WakePass::First : detail::WakePass::Only);
    if (again && s.converged) {
      s = relinearise(s);  // replaces out.problem: not in the same expression as its use
      s = su.wake->couple(*out.problem, s, detail::WakePass::Again);
    }
  }
  if (us && us->active() && s.converged) {
    // The unsteady sections on the quasi-steady linearisation, then once more about the mean loads
    // with them (the increments carry over and settle in a few iterations).
    // A neighbour's secant pairs (FlightStart) seed each pass: its map from increments to
    // increments is nearly this one's.
    Secants seed;
    if (start) seed = {start->secant_dx, start->secant_df};
    const Secants* from = seed.dx.empty() ? nullptr : &seed;
    s = solve_unsteady(*us, *out.problem, s, points, opt, out.unsteady, from);
    int iterations = out.unsteady.iterations;
    const int unsteady_updates = opt.relinearisations > 0 ? opt.unsteady_relinearisations : 0;
    for (int k = 0; k < unsteady_updates && s.converged; ++k) {
      s = relinearise(s);
      s = solve_unsteady(*us, *out.problem, s, points, opt, out.unsteady, from);
      iterations += out.unsteady.iterations;
    }
    out.unsteady.iterations = iterations;
  }
  out.sol = s;
  return out;
}

/// Dissimilar blades from identical ones (quasi-steady sections). The sequence of linearisation
/// updates is solve_condition's, with its first solution (the in-vacuo linearisation) solved for the
/// rotor with every blade nominal: a quarter of the blade unknowns, and only the inflow harmonics
/// that are multiples of N. The first update then linearises every blade about the mean loads of
/// that solution and solves them all from it; identical differences give the identical-blade answer.
/// With unsteady sections, or without linearisation updates, the blades are solved from scratch:
/// starting the delta-airloads iteration from the nominal blades' increments needs the last update
/// about each blade's own mean loads, which leaves the dissimilar harmonics (2/rev hub moments)
/// depending on the start at 4e-4 of the torque.
Solved solve_dissimilar(const AeroSetup& su, const AeroelasticOptions& opt, const TrimProblem& trim, const PeriodicOptions& po,
                        Controls c0, double V, double ct_guess, UnsteadySections& us, int points) {
  if (opt.relinearisations == 0 || us.active()) return solve_condition(su, opt, trim, po, c0, V, ct_guess, nullptr, &us, points);
  AeroSetup nominal = su;
  nominal.dissimilar.clear();
  nominal.pitch_offsets.clear();
  AeroelasticOptions first_only = opt;
  first_only.relinearisations = 0;
  Solved first = solve_condition(nominal, first_only, trim, po, c0, V, ct_guess, nullptr, &us, points);
  if (!first.sol.converged) return solve_condition(su, opt, trim, po, c0, V, ct_guess, nullptr, &us, points);
  first.mean_aero = mean_aero_loads(*first.problem, first.sol);  // the first update's point
  return solve_condition(su, opt, trim, po, first.sol.c, V, ct_guess, &first, &us, points);
}

PeriodicOptions periodic_options(const AeroelasticOptions& opt, int blades, bool hover) {
  PeriodicOptions po;
  po.axisymmetric = hover;
  po.harmonics = hover ? 0 : (opt.harmonics > 0 ? opt.harmonics : 2 * blades + 2);
  po.samples = hover ? 0 : opt.time_points;
  po.tolerance = opt.tolerance;
  po.max_iterations = opt.max_iterations;
  return po;
}

RotorPerformance performance(const AeroSetup& su, const PeriodicProblem& pb, const PeriodicSolution& s) {
  const PeriodicProblem::Means m = pb.means(s);
  RotorPerformance p;
  const double R = su.blade.radius;
  p.thrust_N = m.thrust;
  p.torque_Nm = m.torque;
  p.power_W = m.torque * su.omega;
  p.CT = m.thrust / su.thrust_scale;
  p.CQ = m.torque / (su.thrust_scale * R);
  p.CP = p.CQ;
  const RotorFlow flow = rotor_flow(pb.blade().env, s.c.shaft);
  const Eigen::VectorXd x = s.X.col(0);
  p.induced_ratio = su.wake ? su.wake->report().mean_induced : su.inflow.mean_induced(x, flow);
  p.inflow_ratio = flow.lambda_free + p.induced_ratio;
  return p;
}

/// The tip relative to the blade attachment at an instant: flap (up), lag (aft) [m] and twist [rad]
/// in the axes of the section outboard of the pitch bearing (after the hinge and bearing rotations).
std::array<double, 3> tip_elastic(const Linearised& l, const InstantState& st) {
  const ModalModel& m = l.modal;
  const BeamSystem& sys = l.sys;
  const double dth = control_pitch(st.c, st.psi) - m.collective;
  const Eigen::VectorXd q = m.steady.q + m.Psi * dth + m.Phi * st.eta;
  auto state = [&](const BeamNode& n) {
    Vector6d u = Vector6d::Zero();
    for (int c = 0; c < 6; ++c)
      if (n.dof[c] >= 0) u(c) = q(n.dof[c]);
    return u;
  };
  // The attachment: the node on the outboard side of the pitch bearing (the control input's DOF).
  const DofSpring& bearing = sys.springs[static_cast<std::size_t>(m.pitch_spring)];
  const BeamNode* root = &sys.nodes.front();
  for (const BeamNode& n : sys.nodes)
    if (bearing.b >= 0 && n.dof[3] == bearing.b) root = &n;
  const BeamNode& tip = sys.nodes.back();
  const Vector6d ur = state(*root), ut = state(tip);
  const Matrix3d Rr = rotation_and_tangent(ur.tail<3>()).R, Rt = rotation_and_tangent(ut.tail<3>()).R;
  // Root section axes (undeformed blade frame turned by the root's rotation) and the tip in them.
  const Matrix3d E = Rr * root->frame;
  const Vector3d d = E.transpose() * ((tip.position + ut.head<3>()) - (root->position + ur.head<3>())) -
                     root->frame.transpose() * (tip.position - root->position);
  // Elastic twist: the tip section's rotation relative to the root section's, less the built-in one.
  const Matrix3d undeformed = root->frame.transpose() * tip.frame;
  const Matrix3d deformed = (Rr * root->frame).transpose() * (Rt * tip.frame);
  const Eigen::AngleAxisd rel(undeformed.transpose() * deformed);
  const double twist = (rel.angle() * rel.axis()).x();
  return {d.z(), -d.y(), twist};
}

/// Arc length of the pitch bearing (the blade end of the pitch-link spring) along the beam [m].
double bearing_arc_length(const Linearised& l) {
  const DofSpring& link = l.sys.springs[static_cast<std::size_t>(l.modal.pitch_spring)];
  for (const BeamNode& n : l.sys.nodes)
    if (link.b >= 0 && n.dof[3] == link.b) return n.s;
  return 0.0;
}

}  // namespace

HoverResult analyse_hover(const RotorModel& rotor, const AeroelasticInputs& in, const HoverSpec& spec,
                          const AeroelasticOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const AeroSetup su(rotor, in, opt);
  HoverResult out;
  out.rotor = rotor.name;
  out.blades = rotor.blades;
  out.rpm = rotor.nominal_rpm;
  out.solidity = solidity(rotor, in.aero);
  const PeriodicOptions po = periodic_options(opt, rotor.blades, true);
  const bool by_ct = !spec.ct.empty();
  const std::size_t n = by_ct ? spec.ct.size() : spec.collective_deg.size();
  if (n == 0) throw InputError(rotor.name, "hover", "no collective or thrust coefficient given");
  std::unique_ptr<Solved> prev;
  for (std::size_t i = 0; i < n; ++i) {
    TrimProblem trim;
    trim.flap_span = su.flap_span;
    double ct_guess;
    Controls c;
    if (by_ct) {
      trim.collective_only = true;
      trim.ct = spec.ct[i];
      ct_guess = spec.ct[i];
      c = prev ? prev->sol.c : estimate_controls(su, ct_guess, 0.0, 0.0);
      c.theta1c = c.theta1s = c.shaft = 0.0;
    } else {
      c.theta0 = spec.collective_deg[i] * kDeg;
      ct_guess = std::max(kHoverCtGuessFloor, estimate_ct(su, c.theta0, 0.0));
    }
    auto sv = std::make_unique<Solved>(solve_condition(su, opt, trim, po, c, 0.0, ct_guess, prev.get()));
    HoverPoint p;
    p.converged = sv->sol.converged;
    if (su.wake) p.wake = su.wake->report(), p.converged = p.converged && p.wake->converged;
    p.collective_deg = sv->sol.c.theta0 / kDeg;
    const double tw75 = in.aero.lifting_line.twist_deg.empty() ? 0.0 : in.aero.lifting_line.twist_deg.at(0.75);
    p.theta75_deg = p.collective_deg + tw75;
    p.perf = performance(su, *sv->problem, sv->sol);
    p.figure_of_merit = p.perf.CT > 0 && p.perf.CP > 0 ? std::pow(p.perf.CT, 1.5) / std::sqrt(2.0) / p.perf.CP : 0.0;
    const InstantState st = sv->problem->instant(sv->sol, 0);
    const auto tip = tip_motion(sv->lin[0]->aero, st);
    p.tip_flap_m = tip[0];
    p.tip_lag_m = tip[1];
    p.tip_torsion_deg = tip[2] / kDeg;
    const auto el = tip_elastic(*sv->lin[0], st);
    p.tip_elastic_flap_m = el[0];
    p.tip_elastic_lag_m = el[1];
    p.tip_elastic_torsion_deg = el[2] / kDeg;
    p.coning_deg = std::atan2(tip[0], su.flap_span) / kDeg;
    const std::vector<StationLoads> sl = station_results(sv->lin[0]->aero, st);
    const RotorFlow flow{0.0, 0.0};
    for (std::size_t k = 0; k < sl.size(); ++k) {
      const AeroStation& a = sv->lin[0]->stations[k];
      p.r.push_back(a.r);
      p.dct_dr.push_back(rotor.blades * sl[k].force.z() * su.blade.radius / su.thrust_scale);
      p.alpha_deg.push_back(sl[k].alpha / kDeg);
      p.inflow.push_back(su.inflow.induced(st.x, a.r, 0.0, flow) + (su.wake ? su.wake->field()->at(0.0, k) : 0.0));
    }
    out.points.push_back(std::move(p));
    prev = std::move(sv);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

FlightResult analyse_flight(const RotorModel& rotor, const AeroelasticInputs& in, const FlightSpec& spec,
                            const AeroelasticOptions& opt) {
  return detail::analyse_flight_then(rotor, in, spec, opt, {});
}

FlightResult detail::analyse_flight_then(const RotorModel& rotor, const AeroelasticInputs& in, const FlightSpec& spec,
                                         const AeroelasticOptions& opt, const FlightContinuation& then) {
  const auto t0 = std::chrono::steady_clock::now();
  AeroSetup su(rotor, in, opt);
  FlightResult out;
  out.rotor = rotor.name;
  out.blades = rotor.blades;
  out.rpm = rotor.nominal_rpm;
  out.method = opt.method;
  out.trim_type = spec.trim.type;
  out.clockwise = in.aero.clockwise;
  out.flap_span = su.flap_span;
  const double OR = su.omega * su.blade.radius;
  const double shaft0 = spec.shaft_deg * kDeg;
  // The flight speed: given, or from mu at the given shaft angle. A propulsive trim moves the shaft:
  // then mu is held and the speed follows the trimmed angle (FORMATS.md section 7), or the given
  // speed is held.
  const double V = spec.speed ? *spec.speed : spec.mu.value_or(0.0) * OR / std::cos(shaft0);
  if (spec.trim.type == TrimType::Propulsive && !spec.speed) su.env.held_mu = spec.mu.value_or(0.0);
  PeriodicOptions po = periodic_options(opt, rotor.blades, false);
  if (su.wake && opt.time_points == 0) po.samples = wake_grid_points(in.aero.wake, rotor.blades, po.harmonics);

  TrimProblem trim;
  trim.type = spec.trim.type;
  trim.ct = spec.trim.ct;
  trim.roll = in.aero.clockwise ? -spec.trim.roll_Nm : spec.trim.roll_Nm;  // solved as the mirror image
  trim.pitch = spec.trim.pitch_Nm;
  trim.weight = spec.trim.weight_N;
  trim.drag_area = spec.trim.drag_area_m2;
  trim.flap_span = su.flap_span;
  double ct_guess = spec.trim.ct;
  if (spec.trim.type == TrimType::Propulsive) ct_guess = spec.trim.weight_N / su.thrust_scale;
  if (spec.trim.type == TrimType::None) ct_guess = 0.005;
  Controls c = estimate_controls(su, ct_guess, V * std::cos(shaft0) / OR, shaft0);
  if (spec.trim.type == TrimType::Propulsive) {
    // Tilt the shaft forward against the fuselage drag: tan(-a_s) ~ D / W.
    const double D = 0.5 * su.env.density * V * V * spec.trim.drag_area_m2;
    c.shaft = -std::atan2(D, spec.trim.weight_N);
    c = estimate_controls(su, ct_guess, V * std::cos(c.shaft) / OR, c.shaft);
  }
  const FlightStart* start = opt.start && spec.trim.type != TrimType::None ? opt.start.get() : nullptr;
  if (start) {
    c.theta0 = start->theta0, c.theta1c = start->theta1c, c.theta1s = start->theta1s;
    if (spec.trim.type == TrimType::Propulsive) c.shaft = start->shaft;
  }
  if (spec.trim.controls_given) {
    c.theta0 = spec.trim.theta0_deg * kDeg;
    c.theta1c = spec.trim.theta1c_deg * kDeg;
    c.theta1s = spec.trim.theta1s_deg * kDeg;
  }

  // Output series: K azimuths, a multiple of N so that the other blades fall on the grid.
  const int N = rotor.blades;
  const int K = (std::max(opt.output_points, 2 * (2 * N + 2)) + N - 1) / N * N;
  // The sections' unsteady airfoils (none when quasi-steady), on the lifting line of the beam mesh.
  const BeamSystem mesh = build_beam_system(su.blade, {opt.elements});
  UnsteadySections us(make_stations(mesh, su.blade, in.aero.lifting_line, opt.aero_points), in.aero.lifting_line, su.env,
                      rotor.name);
  int points = 0;

  Solved sv;
  if (opt.method == PeriodicMethod::HarmonicBalance) {
    points = response_points(opt, PeriodicProblem::grid_points(po, N, su.inflow, !su.dissimilar.empty()), 1);
    if (start) us.set_warm_states(start->sections);
    sv = !su.dissimilar.empty() && !start ? solve_dissimilar(su, opt, trim, po, c, V, ct_guess, us, points)
                                          : solve_condition(su, opt, trim, po, c, V, ct_guess, nullptr, &us, points, start);
  } else {
    if (su.wake)
      throw InputError(rotor.name, "--method time_marching", "is not coupled to the vortex_wake inflow (use harmonic_balance)");
    if (spec.trim.type != TrimType::None)
      throw InputError(rotor.name, "--method time_marching", "checks a given set of controls only (trim type none)");
    TimeMarchOptions to;
    to.steps_per_rev = opt.steps_per_rev;
    to.max_revolutions = opt.max_revolutions;
    to.tolerance = opt.march_tolerance;
    sv.lin = linearise_all(su, opt, c.theta0, {}, nullptr, V, c.shaft);
    sv.problem = make_problem(su, sv.lin, trim, po);
    const MarchResult mr = march_to_periodic(*sv.problem, c, ct_guess, to, us.active() ? &us : nullptr);
    sv.sol = mr.solution;
    if (us.active()) {
      // The rotor means come from the problem's airloads: give it the sections' periodic response
      // to the marched solution (the march's own increments are per step, not per grid point).
      const int nt = sv.problem->basis().samples();
      const int pts = response_points(opt, nt, 1);
      sv.problem->set_coefficient_increments(UnsteadySections::increments(us.periodic(*sv.problem, sv.sol, pts), pts / nt));
    }
  }
  const PeriodicProblem& pb = *sv.problem;
  const PeriodicSolution& s = sv.sol;
  out.converged = s.converged;
  out.trim_residual = s.trim_residual;
  out.residual = s.residual;
  out.iterations = s.iterations;
  out.shaft_deg = s.c.shaft / kDeg;
  out.speed_mps = flight_speed(sv.lin[0]->aero.env, s.c.shaft);
  out.mu = out.speed_mps * std::cos(s.c.shaft) / OR;
  out.theta0_deg = s.c.theta0 / kDeg;
  out.theta1c_deg = s.c.theta1c / kDeg;
  out.theta1s_deg = s.c.theta1s / kDeg;
  const double tw75 = in.aero.lifting_line.twist_deg.empty() ? 0.0 : in.aero.lifting_line.twist_deg.at(0.75);
  out.theta75_deg = out.theta0_deg + tw75;
  out.perf = performance(su, pb, s);
  const PeriodicProblem::Means mv = pb.means(s);
  out.beta0_deg = mv.beta0 / kDeg;
  out.beta1c_deg = mv.beta1c / kDeg;
  out.beta1s_deg = mv.beta1s / kDeg;
  out.harmonics = pb.basis().harmonics().back();
  out.time_points = pb.basis().samples();
  out.inflow_states = su.inflow.size();
  for (const Mode& m : sv.lin[0]->modal.modes) out.modes.push_back({m.kind, m.order, m.per_rev});
  out.unsteady = us.model();
  out.unsteady_iterations = sv.unsteady.iterations;
  out.unsteady_change = sv.unsteady.change;
  if (su.wake) out.wake = su.wake->report(), out.converged = out.converged && out.wake->converged;
  if (us.active() && opt.method == PeriodicMethod::HarmonicBalance) out.converged = out.converged && sv.unsteady.settled;
  // The sections' periodic response to the solution at the output azimuths (every K-th of its grid).
  UnsteadySections::Periodic response;
  std::vector<IncrementSource> output_sources;
  if (us.active()) {
    points = response_points(opt, pb.basis().samples(), K);  // a multiple of the outputs' too
    response = us.periodic(pb, s, points);
    for (int b = 0; b < response.blades; ++b)
      for (int k = 0; k < K; ++k)
        output_sources.emplace_back(&response.delta[static_cast<std::size_t>(b * points + k * (points / K))]);
  }
  // Section loads at r/R 0.1..0.9 on the blade (arc length r R - hub radius), then at the stations asked for.
  const double L = sv.lin[0]->sys.length;
  std::vector<double> s_out;
  for (int k = 1; k <= 9; ++k) {
    const double sk = k / 10.0 * su.blade.radius - su.blade.hub_radius;
    if (sk > kArcMargin * L && sk < L * (1 - kArcMargin)) {
      s_out.push_back(sk);
      out.section_loads.push_back({k / 10.0, {}});
    }
  }
  for (const double st : opt.section_load_stations) {
    s_out.push_back(st * L);
    out.station_loads.push_back({(su.blade.hub_radius + st * L) / su.blade.radius, {}});
  }
  // The pitch link's moment: the torsion that force summation puts through the section at the
  // bearing (the spring's own deflection is a rotation-vector component, which the bending at the
  // root mixes into at second order).
  const std::size_t at_bearing = s_out.size();
  s_out.push_back(bearing_arc_length(*sv.lin[0]));
  for (const AeroStation& a : sv.lin[0]->stations) out.disk.r.push_back(a.r);
  std::array<std::vector<double>, 6> rot;
  for (int k = 0; k < K; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / K;
    out.psi_deg.push_back(psi / kDeg);
    InstantState st = pb.instant_at(s, psi);
    if (!output_sources.empty()) st.coefficients = &output_sources[static_cast<std::size_t>(k)];
    const auto tip = tip_motion(sv.lin[0]->aero, st);
    out.tip_flap_m.push_back(tip[0]);
    out.tip_lag_m.push_back(tip[1]);
    out.tip_torsion_deg.push_back(tip[2] / kDeg);
    const std::vector<StationLoads> sl = station_results(sv.lin[0]->aero, st);
    std::vector<double> al, ma, cn, cm, cc, sep;
    for (std::size_t i = 0; i < sl.size(); ++i) {
      const StationLoads& l = sl[i];
      al.push_back(l.alpha / kDeg);
      ma.push_back(l.mach);
      const double c_n = l.coef.cl * l.tip_loss * std::cos(l.alpha) + l.coef.cd * std::sin(l.alpha);
      const double c_c = l.coef.cl * l.tip_loss * std::sin(l.alpha) - l.coef.cd * std::cos(l.alpha);
      cn.push_back(l.mach * l.mach * c_n);
      cm.push_back(l.mach * l.mach * l.coef.cm);
      cc.push_back(l.mach * l.mach * c_c);
      if (us.active()) sep.push_back(response.coef[static_cast<std::size_t>(k * (points / K))][i].f);
    }
    out.disk.alpha_deg.push_back(al);
    out.disk.mach.push_back(ma);
    out.disk.m2cn.push_back(cn);
    out.disk.m2cm.push_back(cm);
    out.disk.m2cc.push_back(cc);
    if (us.active()) out.disk.separation.push_back(sep);
    const BladeLoads bl = blade_loads(sv.lin[0]->aero, st, second_derivative(pb, s, psi), sl, s_out);
    out.root_loads.push_back(bl.root);
    out.pitch_link_moment_Nm.push_back(-bl.at[at_bearing](3));  // what the link exerts on the blade
    for (int c6 = 0; c6 < 6; ++c6) rot[static_cast<std::size_t>(c6)].push_back(bl.root(c6));
    for (std::size_t i = 0; i < out.section_loads.size(); ++i) out.section_loads[i].loads.push_back(bl.at[i]);
    for (std::size_t i = 0; i < out.station_loads.size(); ++i)
      out.station_loads[i].loads.push_back(bl.at[out.section_loads.size() + i]);
  }
  // Hub loads: blade b at psi + 2 pi b / N is blade 0 at grid point k + b K / N; dissimilar blades
  // are each summed where they are.
  std::vector<Vector6d> hub =
      pb.dissimilar() ? std::vector<Vector6d>(static_cast<std::size_t>(K), Vector6d::Zero()) : hub_loads_fixed(out.root_loads, N);
  if (pb.dissimilar()) {
    for (int b = 0; b < N; ++b) {
      double mean_flap = 0.0;
      for (int k = 0; k < K; ++k) {
        const double psi = 2.0 * std::numbers::pi * k / K;
        InstantState st = pb.instant_at(s, psi, b);
        if (!output_sources.empty()) st.coefficients = &output_sources[static_cast<std::size_t>(b * K + k)];
        const BladeAero& ba = pb.blade(b);
        const Vector6d root =
            b == 0
                ? out.root_loads[static_cast<std::size_t>(k)]
                : blade_loads(ba, st, second_derivative(pb, s, psi, b), station_results(ba, st), std::span<const double>{}).root;
        hub[static_cast<std::size_t>(k)] += aero::to_hub_frame(root, st.psi);
        mean_flap += tip_motion(ba, st)[0] / K;
      }
      out.tracking_tip_flap_m.push_back(mean_flap);
    }
  }
  std::array<std::vector<double>, 6> fixed;
  for (const Vector6d& h : hub)
    for (std::size_t c6 = 0; c6 < 6; ++c6) fixed[c6].push_back(h(static_cast<Eigen::Index>(c6)));
  for (int n = 0; n <= 2 * N; ++n) out.hub_fixed.harmonics.push_back(n);
  for (int n = 0; n <= 2 * N + 1; ++n) out.hub_rotating.harmonics.push_back(n);
  for (std::size_t c6 = 0; c6 < 6; ++c6) {
    out.hub_fixed.c[c6] = harmonics_of(fixed[c6], 2 * N);
    out.hub_rotating.c[c6] = harmonics_of(rot[c6], 2 * N + 1);
  }
  if (out.clockwise)
    for (std::size_t c6 : {1, 3, 5}) {
      for (double& v : out.hub_fixed.c[c6].cos) v = -v;
      for (double& v : out.hub_fixed.c[c6].sin) v = -v;
    }
  const double T = std::abs(out.hub_fixed.c[2].cos[0]);
  const double Q = std::abs(out.hub_fixed.c[5].cos[0]);
  for (std::size_t c6 = 0; c6 < 6; ++c6) {
    const double ref = c6 < 3 ? T : Q;
    out.vibratory[c6] = ref > 0 ? out.hub_fixed.c[c6].amplitude(static_cast<std::size_t>(N)) / ref : 0.0;
  }
  if (su.airframe && out.converged)
    out.vibration = std::make_shared<VibrationResult>(coupled_vibration(*su.airframe, out, pb.dissimilar()));
  out.warnings = su.warnings;
  if (opt.method == PeriodicMethod::HarmonicBalance && out.converged) {
    auto st = std::make_shared<FlightStart>();
    st->theta0 = s.c.theta0, st->theta1c = s.c.theta1c, st->theta1s = s.c.theta1s, st->shaft = s.c.shaft;
    if (us.active()) {
      st->increments = pb.coefficient_increments(), st->sections = us.warm_states();
      st->secant_dx = sv.unsteady.secants.dx, st->secant_df = sv.unsteady.secants.df;
    }
    out.start = std::move(st);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (then && out.converged) then(FlightContext{su, pb, s, us.active() ? &us : nullptr, out});
  return out;
}

}  // namespace cbm::dyn
