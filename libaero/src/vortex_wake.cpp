// The vortex wake's driver (cbm/aero/vortex_wake.hpp): checks the coupling's inputs, maps them from its
// azimuth grid onto the wake's (periodic cubic interpolation in the blade's rotating frame), runs the
// steps (roll-up, cores, prescribed or relaxed geometry, induced velocity) and maps the induced velocity
// back.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cbm/core/threads.hpp"
#include "cbm/error.hpp"
#include "wake_model.hpp"

namespace cbm::aero {
namespace {
// A lifting line's tip at r/R 1 to the rounding of its station positions [-].
constexpr double kTipRounding = 1e-12;
}  // namespace

using wake::Model;
using wake::Topology;

struct VortexWake::State {
  Model model;
  WakeInflow result;
  bool has_result = false;
  int azimuths = 1;  // of the coupling's grid at the last update
  int jobs = 1;
  Eigen::MatrixXd station_map;  // lambda_influence's v_z map of the slices, kept for its storage
};

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// The prescribed geometries take |CT| at least this: a wake without descent would lie in the rotor plane
// and pass through the blades [-].
constexpr double kMinimumCt = 1e-5;
// Glauert's momentum inflow of the rigid wake: Newton iterations and tolerance on lambda_i [-].
constexpr int kMomentumIterations = 50;
constexpr double kMomentumTolerance = 1e-12;
// Core of the bound vortex in chords: the bound circulation stands for vorticity spread over the chord,
// whose field a chord away peaks near gamma / 2 = Gamma / (2 c) (a uniform chordwise sheet); the Vatistas
// core of that peak, Gamma / (2 sqrt(2) pi rc), has rc = c / (sqrt(2) pi) = 0.225 c [-].
constexpr double kBoundCoreChords = 0.225;
// The same radius is the least core a lifting-line point sees: a blade averages what a passing vortex
// induces over its chord, so that seen from the lifting line no vortex is thinner than a chordwise sheet
// (a lifting line would otherwise turn a close blade-vortex passage into a spike the blade does not feel) [-].
constexpr double kLiftingLineCoreChords = kBoundCoreChords;
// Least core, in chords, of the near-wake lattice's lines in the velocity that moves the wake: the
// lattice resolves the span finer than the chord near the tip, and its lines, thinner, would wind round one
// another within a step; a lifting line resolves nothing finer than its chord [-].
constexpr double kNearConvectionCoreChords = 0.5;
// A step counts as dividing the near wake when the quotient is an integer to this tolerance [-].
constexpr double kWhole = 1e-9;

void fail(const std::string& source, const std::string& item, const std::string& problem) {
  throw InputError(source, item, problem);
}

/// Four-point Lagrange weights at fraction u in [0, 1) of the interval between nodes 0 and 1 (nodes -1 .. 2).
std::array<double, 4> cubic_weights(double u) {
  return {-u * (u - 1.0) * (u - 2.0) / 6.0, (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0, -(u + 1.0) * u * (u - 2.0) / 2.0,
          (u + 1.0) * u * (u - 1.0) / 6.0};
}

/// Periodic cubic interpolation of samples at psi_j = 2 pi j / count: the indices and weights at psi.
struct Stencil {
  std::array<int, 4> index{};
  std::array<double, 4> weight{};
};
Stencil stencil(double psi, int count) {
  Stencil st;
  if (count == 1) {
    st.index = {0, 0, 0, 0};
    st.weight = {0.0, 1.0, 0.0, 0.0};
    return st;
  }
  const double x = psi / kTwoPi * count;
  const double fl = std::floor(x);
  const int j = static_cast<int>(fl);
  st.weight = cubic_weights(x - fl);
  for (int k = 0; k < 4; ++k) st.index[static_cast<std::size_t>(k)] = ((j - 1 + k) % count + count) % count;
  return st;
}

void check_matrix_finite(const Eigen::MatrixXd& m, const std::string& source, const std::string& item) {
  if (!m.allFinite()) fail(source, item, "has a value that is not finite");
}

}  // namespace

double WakeInflow::lambda(int blade, int azimuth, int station) const {
  if (lambda_i.empty()) throw InputError("", "vortex wake", "no induced velocity before the first update");
  if (lambda_i.size() > 1) return lambda_i.at(static_cast<std::size_t>(blade))(azimuth, station);
  const Eigen::MatrixXd& l = lambda_i.front();
  const int rows = static_cast<int>(l.rows());
  if (rows == 1) return l(0, station);
  if (rows % blades != 0)
    throw InputError("", "vortex wake", fmt::format("{} azimuths are not a multiple of {} blades", rows, blades));
  return l((azimuth + blade * rows / blades) % rows, station);
}

VortexWake::VortexWake(const WakeSpec& spec, const WakeRotor& rotor, std::string source)
    : spec_(spec), rotor_(rotor), source_(std::move(source)) {
  if (!(rotor.radius_m > 0.0) || !std::isfinite(rotor.radius_m))
    fail(source_, "radius", fmt::format("must be positive, got {}", rotor.radius_m));
  if (!(rotor.tip_speed_m_s > 0.0) || !std::isfinite(rotor.tip_speed_m_s))
    fail(source_, "speed", fmt::format("tip speed must be positive, got {} m/s", rotor.tip_speed_m_s));
  if (!(rotor.kinematic_viscosity_m2_s >= 0.0) || !std::isfinite(rotor.kinematic_viscosity_m2_s))
    fail(source_, "air", fmt::format("kinematic viscosity must be 0 or positive, got {}", rotor.kinematic_viscosity_m2_s));
  if (!std::isfinite(rotor.twist_deg)) fail(source_, "aero.twist", "twist is not finite");
  validate(spec, rotor.tip_chord_m / rotor.radius_m, rotor.blades, source_);
}

VortexWake::~VortexWake() = default;
VortexWake::VortexWake(VortexWake&&) noexcept = default;
VortexWake& VortexWake::operator=(VortexWake&&) noexcept = default;

namespace {

struct Dimensions {
  int lines = 1, stations = 0, azimuths = 1;
  bool axisymmetric = false;
};

Dimensions check_inputs(const LiftingLine& ll, const RotorFlow& flow, int blades, const std::string& src) {
  Dimensions d;
  d.stations = static_cast<int>(ll.r.size());
  if (d.stations < 1) fail(src, "vortex wake lifting line", "needs at least one station");
  if (!(std::isfinite(ll.root) && std::isfinite(ll.tip)) || !(ll.root >= 0.0 && ll.root < ll.tip && ll.tip <= 1.0 + kTipRounding))
    fail(src, "vortex wake lifting line", fmt::format("root {} and tip {} must satisfy 0 <= root < tip <= 1", ll.root, ll.tip));
  for (int i = 0; i < d.stations; ++i) {
    const double r = ll.r[static_cast<std::size_t>(i)];
    if (!std::isfinite(r) || r <= ll.root || r >= ll.tip || (i > 0 && r <= ll.r[static_cast<std::size_t>(i - 1)]))
      fail(src, "vortex wake lifting line",
           fmt::format("station {} at r/R = {} must lie strictly between root {}, tip {} and increase", i, r, ll.root, ll.tip));
  }
  d.lines = static_cast<int>(ll.gamma.size());
  if (d.lines != 1 && d.lines != blades)
    fail(src, "vortex wake lifting line",
         fmt::format("circulation for {} lines: give 1 (identical blades) or {}", d.lines, blades));
  d.azimuths = static_cast<int>(ll.gamma.front().rows());
  for (int w = 0; w < d.lines; ++w) {
    const Eigen::MatrixXd& g = ll.gamma[static_cast<std::size_t>(w)];
    if (g.rows() != d.azimuths || g.cols() != d.stations)
      fail(src, "vortex wake lifting line",
           fmt::format("circulation of line {} is {} x {}, expected {} azimuths x {} stations", w, g.rows(), g.cols(), d.azimuths,
                       d.stations));
    check_matrix_finite(g, src, "vortex wake circulation");
  }
  if (d.azimuths != 1 && d.azimuths < 4)
    fail(src, "vortex wake lifting line", fmt::format("{} azimuths: give 1 (axisymmetric hover) or at least 4", d.azimuths));
  d.axisymmetric = d.azimuths == 1;
  if (!std::isfinite(flow.mu) || !std::isfinite(flow.lambda_free) || flow.mu < 0.0)
    fail(src, "vortex wake flow",
         fmt::format("mu = {} must be finite and >= 0, lambda_free = {} finite", flow.mu, flow.lambda_free));
  if (d.axisymmetric && flow.mu != 0.0)
    fail(src, "vortex wake flow", fmt::format("one azimuth (axisymmetric) needs mu = 0, got {}", flow.mu));
  if (!ll.position.empty()) {
    if (static_cast<int>(ll.position.size()) != d.lines)
      fail(src, "vortex wake lifting line",
           fmt::format("positions for {} lines, circulation for {}", ll.position.size(), d.lines));
    for (const std::vector<Eigen::Matrix3Xd>& pl : ll.position) {
      if (static_cast<int>(pl.size()) != d.azimuths)
        fail(src, "vortex wake lifting line", fmt::format("positions at {} azimuths, circulation at {}", pl.size(), d.azimuths));
      for (const Eigen::Matrix3Xd& p : pl) {
        if (p.cols() != d.stations)
          fail(src, "vortex wake lifting line", fmt::format("positions of {} stations, expected {}", p.cols(), d.stations));
        check_matrix_finite(p, src, "vortex wake positions");
      }
    }
  }
  return d;
}

Topology make_topology(const WakeSpec& spec, int blades, const Dimensions& d) {
  Topology t;
  t.blades = blades;
  t.lines = d.lines;
  t.stations = d.stations;
  t.edges = d.stations + 1;
  t.steps = static_cast<int>(std::lround(360.0 / spec.azimuth_step_deg));
  t.axisymmetric = d.axisymmetric;
  t.slices = d.axisymmetric ? 1 : t.steps;
  t.dpsi = kTwoPi / t.steps;
  t.near = static_cast<int>(std::ceil(spec.near_wake_deg / spec.azimuth_step_deg - kWhole));
  t.ages = spec.turns * t.steps;
  t.inboard = spec.inboard_lines;
  t.far_lines = spec.inboard_lines + 1;
  t.ext_factor = spec.extension_step_factor;
  t.ext_max = spec.far_wake_radii > 0.0 ? spec.far_wake_max_turns * t.steps / t.ext_factor : 0;
  return t;
}

void allocate(Model& w) {
  const Topology& t = w.topo;
  w.slices.assign(static_cast<std::size_t>(t.lines), std::vector<wake::Slice>(static_cast<std::size_t>(t.slices)));
  for (std::vector<wake::Slice>& line : w.slices)
    for (wake::Slice& sl : line) {
      sl.near.assign(static_cast<std::size_t>((t.near + 1) * t.edges), Vector3d::Zero());
      sl.far.assign(static_cast<std::size_t>(t.far_ages() * t.far_lines), Vector3d::Zero());
      sl.stations.assign(static_cast<std::size_t>(t.stations), Vector3d::Zero());
      sl.edge_velocity.assign(static_cast<std::size_t>(t.edges), Vector3d::Zero());
    }
  w.has_geometry = false;
}

/// Blade azimuth of line w at wake time psi [rad].
double blade_azimuth(const Topology& t, int line, double psi) { return psi + (t.lines > 1 ? kTwoPi * line / t.blades : 0.0); }

/// The lifting line of every line at every wake slice: stations and age-0 edges (hub frame, on R).
void place_lifting_lines(Model& w, const LiftingLine& ll, int azimuths) {
  const Topology& t = w.topo;
  const int n = t.stations;
  w.edge_r.resize(static_cast<std::size_t>(t.edges));
  w.edge_r.front() = ll.root;
  w.edge_r.back() = ll.tip;
  for (int e = 1; e < n; ++e)
    w.edge_r[static_cast<std::size_t>(e)] = 0.5 * (ll.r[static_cast<std::size_t>(e - 1)] + ll.r[static_cast<std::size_t>(e)]);
  for (int line = 0; line < t.lines; ++line)
    for (int s = 0; s < t.slices; ++s) {
      wake::Slice& sl = w.slices[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
      const double psi = s * t.dpsi, a = blade_azimuth(t, line, psi);
      // Stations in the blade's rotating frame (interpolated there), then turned to the blade's azimuth.
      std::vector<Vector3d> q(static_cast<std::size_t>(n));
      if (ll.position.empty()) {
        for (int i = 0; i < n; ++i) q[static_cast<std::size_t>(i)] = Vector3d(ll.r[static_cast<std::size_t>(i)], 0.0, 0.0);
      } else {
        const Stencil st = stencil(psi, azimuths);
        for (int i = 0; i < n; ++i) {
          Vector3d x = Vector3d::Zero();
          for (int k = 0; k < 4; ++k) {
            const int j = st.index[static_cast<std::size_t>(k)];
            const double aj = blade_azimuth(t, line, kTwoPi * j / azimuths);
            x += st.weight[static_cast<std::size_t>(k)] *
                 wake::rotate_z(ll.position[static_cast<std::size_t>(line)][static_cast<std::size_t>(j)].col(i), -aj);
          }
          q[static_cast<std::size_t>(i)] = x;
        }
      }
      for (int i = 0; i < n; ++i) sl.stations[static_cast<std::size_t>(i)] = wake::rotate_z(q[static_cast<std::size_t>(i)], a);
      // Edges: halfway between stations, extrapolated along the line to the root and the tip.
      auto along = [&](int i0, int i1, double r) {
        const double r0 = ll.r[static_cast<std::size_t>(i0)], r1 = ll.r[static_cast<std::size_t>(i1)];
        const Vector3d& x0 = q[static_cast<std::size_t>(i0)];
        if (i0 == i1) return Vector3d((r / r0) * x0);
        return Vector3d(x0 + (q[static_cast<std::size_t>(i1)] - x0) * ((r - r0) / (r1 - r0)));
      };
      sl.near_at(t, 0, 0) = wake::rotate_z(along(0, std::min(1, n - 1), ll.root), a);
      sl.near_at(t, 0, n) = wake::rotate_z(along(n - 1, std::max(n - 2, 0), ll.tip), a);
      for (int e = 1; e < n; ++e)
        sl.near_at(t, 0, e) = wake::rotate_z(0.5 * (q[static_cast<std::size_t>(e - 1)] + q[static_cast<std::size_t>(e)]), a);
    }
}

/// Circulation of line w on the wake's time slices (slices x stations).
Eigen::MatrixXd circulation_on_slices(const Topology& t, const Eigen::MatrixXd& g) {
  Eigen::MatrixXd out(t.slices, t.stations);
  const int rows = static_cast<int>(g.rows());
  for (int s = 0; s < t.slices; ++s) {
    const Stencil st = stencil(s * t.dpsi, rows);
    out.row(s).setZero();
    for (int k = 0; k < 4; ++k)
      out.row(s) += st.weight[static_cast<std::size_t>(k)] * g.row(st.index[static_cast<std::size_t>(k)]);
  }
  return out;
}

/// CT of the circulation: (N / pi) over the revolution of sum Gamma_i U_t,i dr_i (Kutta-Joukowski with the
/// in-plane velocity r + mu sin psi of a radial blade in the rotor plane).
double circulation_ct(const Model& w, double mu) {
  const Topology& t = w.topo;
  double sum = 0.0;
  for (int line = 0; line < t.lines; ++line)
    for (int s = 0; s < t.slices; ++s) {
      const wake::Loading& L = w.loading[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
      const double a = blade_azimuth(t, line, s * t.dpsi);
      for (int i = 0; i < t.stations; ++i) {
        const double r = 0.5 * (w.edge_r[static_cast<std::size_t>(i)] + w.edge_r[static_cast<std::size_t>(i + 1)]);
        const double dr = w.edge_r[static_cast<std::size_t>(i + 1)] - w.edge_r[static_cast<std::size_t>(i)];
        sum += L.gamma[static_cast<std::size_t>(i)] * (r + mu * std::sin(a)) * dr;
      }
    }
  return sum / t.slices * (static_cast<double>(t.blades) / t.lines) / std::numbers::pi;
}

/// Glauert's momentum inflow lambda = lambda_free + lambda_i with lambda_i = CT / (2 sqrt(mu^2 + lambda^2)).
double momentum_inflow(double ct, const RotorFlow& f) {
  double li = std::sqrt(0.5 * ct);
  for (int it = 0; it < kMomentumIterations; ++it) {
    const double lam = f.lambda_free + li;
    const double V = std::sqrt(f.mu * f.mu + lam * lam);
    const double r = 2.0 * li * V - ct;
    const double dr = 2.0 * V + 2.0 * li * lam / V;
    const double step = r / dr;
    li -= step;
    if (std::abs(step) < kMomentumTolerance) break;
  }
  return f.lambda_free + li;
}

}  // namespace

const WakeInflow& VortexWake::update(const LiftingLine& ll, const RotorFlow& flow) {
  const Dimensions d = check_inputs(ll, flow, rotor_.blades, source_);
  const int jobs = spec_.jobs > 0 ? spec_.jobs : default_jobs();
  if (!state_ || state_->model.topo.stations != d.stations || state_->model.topo.lines != d.lines ||
      state_->model.topo.axisymmetric != d.axisymmetric) {
    const Size size = VortexWake::size(spec_, rotor_.blades, d.lines, d.stations, d.axisymmetric);
    const double mb = static_cast<double>(size.bytes) / 1e6;
    if (mb > spec_.memory_limit_mb)
      fail(source_, "inflow.turns",
           fmt::format("a wake of {} markers and {} segments needs {:.0f} MB, more than memory_limit_mb = {:.0f} MB "
                       "(fewer turns, a larger azimuth_step_deg or fewer stations)",
                       size.markers, size.segments, mb, spec_.memory_limit_mb));
    state_ = std::make_unique<State>();
    state_->model.topo = make_topology(spec_, rotor_.blades, d);
    allocate(state_->model);
  }
  State& st = *state_;
  st.azimuths = d.azimuths;
  st.jobs = jobs;
  Model& w = st.model;
  const Topology& t = w.topo;
  if (flow.mu > 0.0 && spec_.prescribed == PrescribedWake::Landgrebe)
    fail(source_, "inflow.prescribed", fmt::format("landgrebe is a hover geometry, got mu = {}", flow.mu));

  place_lifting_lines(w, ll, d.azimuths);
  w.loading.assign(static_cast<std::size_t>(t.lines), {});
  for (int line = 0; line < t.lines; ++line)
    wake::roll_up(t, w.edge_r, circulation_on_slices(t, ll.gamma[static_cast<std::size_t>(line)]),
                  w.loading[static_cast<std::size_t>(line)]);
  w.free_stream = Vector3d(flow.mu, 0.0, -flow.lambda_free);
  const double ct = circulation_ct(w, flow.mu);
  CoreGrowth growth;
  growth.initial = spec_.core_radius_chords * rotor_.tip_chord_m / rotor_.radius_m;
  growth.viscosity = rotor_.kinematic_viscosity_m2_s / (rotor_.tip_speed_m_s * rotor_.radius_m);
  growth.strength = wake::mean_tip_strength(w);
  growth.coefficient = spec_.growth_coefficient;
  wake::fill_cores(w, growth);
  w.bound_core = std::max(growth.initial, kBoundCoreChords * rotor_.tip_chord_m / rotor_.radius_m);
  w.near_convection_core = kNearConvectionCoreChords * rotor_.tip_chord_m / rotor_.radius_m;
  w.lifting_line_core = kLiftingLineCoreChords * rotor_.tip_chord_m / rotor_.radius_m;
  w.convection_overlap = spec_.convection_core_segments;

  WakeResiduals res;
  wake::Prescription p;
  p.kind = spec_.prescribed == PrescribedWake::Automatic ? PrescribedWake::Rigid : spec_.prescribed;
  p.ct = std::max(std::abs(spec_.prescribed_ct > 0.0 ? spec_.prescribed_ct : ct), kMinimumCt);
  p.solidity = rotor_.blades * rotor_.tip_chord_m / (std::numbers::pi * rotor_.radius_m);
  p.twist_deg = rotor_.twist_deg;
  p.mu = flow.mu;
  p.lambda = momentum_inflow(p.ct, flow);
  if (!spec_.free || !w.has_geometry) wake::prescribe(w, p);
  wake::place_junction(w);
  const Vector3d carried(p.mu, 0.0, -p.lambda);
  if (spec_.free) wake::carry_sheets(w, p);
  wake::extend(w, spec_, spec_.free ? &carried : nullptr);
  if (spec_.free) {
    const wake::Relaxation r = wake::relax(w, spec_, p, jobs);
    res.geometry = r.rms;
    res.geometry_max = r.max;
    res.geometry_all = r.rms_all;
    res.iterations = r.iterations;
    res.converged = r.converged;
    res.history = r.history;
  }

  std::vector<wake::SegmentSet> sets;
  wake::all_segments(w, jobs, sets);
  const std::vector<std::vector<Eigen::Matrix3Xd>> v = wake::station_velocities(w, sets, jobs);
  // Back onto the coupling's azimuths, interpolated in the blade's rotating frame.
  WakeInflow out;
  out.blades = rotor_.blades;
  out.ct = ct;
  out.velocity.assign(static_cast<std::size_t>(t.lines), std::vector<Eigen::Matrix3Xd>(static_cast<std::size_t>(d.azimuths)));
  out.lambda_i.assign(static_cast<std::size_t>(t.lines), Eigen::MatrixXd(d.azimuths, t.stations));
  for (int line = 0; line < t.lines; ++line)
    for (int j = 0; j < d.azimuths; ++j) {
      const double psi = kTwoPi * j / d.azimuths;
      const Stencil stc = stencil(psi, t.slices);
      Eigen::Matrix3Xd vj = Eigen::Matrix3Xd::Zero(3, t.stations);
      for (int k = 0; k < 4; ++k) {
        const int s = stc.index[static_cast<std::size_t>(k)];
        const double as = blade_azimuth(t, line, s * t.dpsi);
        for (int i = 0; i < t.stations; ++i)
          vj.col(i) += stc.weight[static_cast<std::size_t>(k)] *
                       wake::rotate_z(v[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)].col(i), -as);
      }
      const double aj = blade_azimuth(t, line, psi);
      for (int i = 0; i < t.stations; ++i) vj.col(i) = wake::rotate_z(Vector3d(vj.col(i)), aj);
      out.lambda_i[static_cast<std::size_t>(line)].row(j) = -vj.row(2);
      out.velocity[static_cast<std::size_t>(line)][static_cast<std::size_t>(j)] = std::move(vj);
    }
  double change = 0.0;
  const bool comparable = st.has_result && st.result.lambda_i.size() == out.lambda_i.size() &&
                          st.result.lambda_i.front().rows() == out.lambda_i.front().rows();
  for (std::size_t line = 0; line < out.lambda_i.size(); ++line)
    change = std::max(change, comparable ? (out.lambda_i[line] - st.result.lambda_i[line]).cwiseAbs().maxCoeff()
                                         : out.lambda_i[line].cwiseAbs().maxCoeff());
  res.induced = change;
  out.residuals = res;
  st.result = std::move(out);
  st.has_result = true;
  return st.result;
}

Eigen::MatrixXd VortexWake::lambda_influence() const {
  Eigen::MatrixXd C;
  lambda_influence(C);
  return C;
}

void VortexWake::lambda_influence(Eigen::MatrixXd& C) const {
  if (!state_ || !state_->has_result) throw InputError(source_, "vortex wake", "no influence map before the first update");
  const Model& w = state_->model;
  const Topology& t = w.topo;
  const int n = t.stations, nt = state_->azimuths, L = t.lines, P = t.slices;
  const double mb = 8.0 * (static_cast<double>(L * P * n) * (L * P * n) + static_cast<double>(L * nt * n) * (L * nt * n)) / 1e6;
  if (mb > spec_.memory_limit_mb)
    fail(source_, "inflow.memory_limit_mb",
         fmt::format("the influence map of {} unknowns needs {:.0f} MB, more than {:.0f} MB", L * nt * n, mb,
                     spec_.memory_limit_mb));
  Eigen::MatrixXd& D = state_->station_map;  // v_z at slices from loading at slices
  wake::station_influence(w, state_->jobs, D);
  // Loading at slice t from the coupling's samples, lambda at azimuth j from the slices (periodic cubic;
  // v_z does not turn with the blade frame).
  Eigen::MatrixXd Win = Eigen::MatrixXd::Zero(P, nt), Wout = Eigen::MatrixXd::Zero(nt, P);
  for (int s = 0; s < P; ++s) {
    const Stencil st = stencil(s * t.dpsi, nt);
    for (int k = 0; k < 4; ++k) Win(s, st.index[static_cast<std::size_t>(k)]) += st.weight[static_cast<std::size_t>(k)];
  }
  for (int j = 0; j < nt; ++j) {
    const Stencil st = stencil(kTwoPi * j / nt, P);
    for (int k = 0; k < 4; ++k) Wout(j, st.index[static_cast<std::size_t>(k)]) += st.weight[static_cast<std::size_t>(k)];
  }
  // On the wake's own grid (forward flight: the coupling runs its harmonic balance there) both maps are
  // the identity and C is -D, entry for entry (the same index (line, azimuth, station) on both sides).
  if (P == nt && Win.isIdentity(1e-15) && Wout.isIdentity(1e-15)) {
    C.resize(D.rows(), D.cols());
    C.noalias() = -D;
    return;
  }
  C.setZero(L * nt * n, L * nt * n);
  for (int a = 0; a < L; ++a)
    for (int b = 0; b < L; ++b)
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
          // The (a, i) <- (b, k) block over time: -Wout D_block Win.
          Eigen::MatrixXd block(P, P);
          for (int s = 0; s < P; ++s)
            for (int u = 0; u < P; ++u) block(s, u) = D((a * P + s) * n + i, (b * P + u) * n + k);
          const Eigen::MatrixXd c = -Wout * block * Win;
          for (int j = 0; j < nt; ++j)
            for (int jj = 0; jj < nt; ++jj) C((a * nt + j) * n + i, (b * nt + jj) * n + k) = c(j, jj);
        }
}

WakeGeometry VortexWake::geometry() const {
  WakeGeometry g;
  g.radius_m = rotor_.radius_m;
  g.tip_speed_m_s = rotor_.tip_speed_m_s;
  g.free = spec_.free;
  g.turns = spec_.turns;
  g.azimuth_step_deg = spec_.azimuth_step_deg;
  if (!state_ || !state_->model.has_geometry) return g;
  const Model& w = state_->model;
  const Topology& t = w.topo;
  g.blades = t.blades;
  g.core_radius = w.core_at_half(0);
  g.tip_strength = wake::mean_tip_strength(w);
  if (state_->has_result) g.residuals = state_->result.residuals;
  const double deg = 180.0 / std::numbers::pi;
  for (int k = 0; k < t.blades; ++k) {
    const wake::BladeSlice b = wake::blade_slice(t, k, 0);
    const wake::Slice& sl = w.slices[static_cast<std::size_t>(b.line)][static_cast<std::size_t>(b.slice)];
    auto add = [&](WakeLine& l, const Vector3d& x, int twice_age, bool ext) {
      l.points.push_back(wake::rotate_z(x, b.rotation));
      l.age_deg.push_back(0.5 * twice_age * t.dpsi * deg);
      l.core.push_back(w.core_at_half(twice_age));
      l.extension.push_back(ext);
    };
    auto far_line = [&](WakeLine& l, int f) {
      for (int m = t.near; m <= t.ages; ++m) add(l, sl.far_at(t, m, f), 2 * m, false);
      for (int j = 1; j <= sl.ext_count; ++j) add(l, sl.ext_at(t, j, f), 2 * (t.ages + j * t.ext_factor), true);
    };
    WakeLine tip;
    for (int m = 0; m < t.near; ++m) add(tip, sl.near_at(t, m, t.stations), 2 * m, false);
    far_line(tip, t.tip_line());
    g.tip.push_back(std::move(tip));
    std::vector<WakeLine> inboard(static_cast<std::size_t>(t.inboard));
    for (int f = 0; f < t.inboard; ++f) far_line(inboard[static_cast<std::size_t>(f)], f);
    g.inboard.push_back(std::move(inboard));
    std::vector<Vector3d> edges;
    for (int e = 0; e < t.edges; ++e) edges.push_back(wake::rotate_z(sl.near_at(t, 0, e), b.rotation));
    g.lifting_line.push_back(std::move(edges));
  }
  const wake::Slice& s0 = w.slices[0][0];
  const Vector3d x = s0.far_at(t, std::max(t.near, std::min(t.steps, t.ages)), t.tip_line());
  g.contraction = std::hypot(x.x(), x.y());
  g.mu = w.free_stream.x();
  return g;
}

}  // namespace cbm::aero
