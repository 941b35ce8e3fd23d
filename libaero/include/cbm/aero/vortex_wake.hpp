#pragma once
// Vortex-wake inflow of a rotor (FORMATS.md section 7: `inflow: {model: vortex_wake, free, turns,
// azimuth_step_deg, core_radius_chords}`): the tip-vortex wake of every blade, prescribed or free, and
// the Biot-Savart induced velocity it gives at the lifting-line points of every blade.
//
// Offers: WakeSpec and validate(spec, chord / R, blades, source); VortexWake(spec, rotor) and
//         VortexWake::update(line, flow) -> WakeInflow (induced velocity at the lifting line, residuals);
//         VortexWake::geometry() -> WakeGeometry (for wake.json and the picture, cbm/aero/wake_output.hpp).
//
// Model (sources in docs/vortex_wake.md and the source files):
//  - Lifting line: the bound vortex of every blade runs through its lifting-line points (the quarter
//    chord), panels between edges halfway between stations; panel i carries the bound circulation
//    Gamma_i of its station.
//  - Near wake (ages 0 .. near_wake_deg): the trailed vorticity of every panel edge and the shed
//    vorticity of every panel, a vortex lattice of rings, so that the spanwise loading is resolved.
//  - Far wake (beyond near_wake_deg, `turns` revolutions): the trailed vorticity rolls up (as CAMRAD II's
//    rolled-up wake) into a tip vortex of the peak bound circulation, released at the centroid of the
//    trailed vorticity outboard of the peak, and `inboard_lines` lines that carry the inboard sheet
//    (the trailed vorticity inboard of the peak in groups, released at the groups' centroids); rings
//    between these lines carry the shed vorticity of forward flight. Beyond `turns` the lines continue
//    straight with the velocity of their last revolution until far_wake_radii from the hub.
//  - Straight segments, Biot-Savart with a Vatistas core (cbm/aero/wake_kernel.hpp) growing with wake
//    age (Squire; Bhagwat & Leishman); the lines of the inboard sheet get a core of at least half the
//    width of the sheet they stand for.
//  - Prescribed geometry: Landgrebe's contraction and descent in hover, a rigid skewed helix moving with
//    the free stream and the momentum inflow otherwise. Free geometry: relaxation of the periodic wake,
//    the tip vortices moved by the local velocity (free stream + induced, the segments' cores overlapping)
//    along their trajectories (Bagai & Leishman's five-point scheme); the near wake and the inboard lines
//    carried with the free stream and the momentum inflow (NearWake; the inboard lines contracting with
//    the tip vortex in hover).
//
// Azimuth grids. The wake lives on its own uniform grid of step azimuth_step_deg in both time (the
// azimuth psi_s = s step of blade 0) and wake age (zeta_m = m step), so that a marker of age m at time s is
// the marker of age m - 1 at time s - 1. The coupling's grid (the periodic solution's azimuths psi_j = 2 pi
// j / n of blade 0, any n >= 4, or n = 1 for an axisymmetric hover) is mapped both ways by periodic cubic
// (four-point Lagrange) interpolation in psi: circulation and lifting-line positions onto the wake's
// times, the induced velocity back onto the coupling's azimuths (identical when the grids coincide).
// With n = 1 the wake is steady in the rotating frame (hover): one time slice, every blade a rotated copy.
//
// Blades. Identical blades: the lifting line of blade 0 only; blade k at time psi is blade 0 at psi + 2 pi
// k / N (its induced velocity at azimuth index j is blade 0's at j + k n / N). Dissimilar blades: one
// lifting line per blade (its own circulation and positions), one wake per blade.
//
// Frames and units (FORMATS.md section 7): hub frame x downstream (psi = 0), y toward psi = 90 deg, z up
// the shaft; counterclockwise rotor. Lengths on R, velocities on Omega R, circulation Gamma / (Omega R^2),
// azimuths [rad]. lambda_i = -v_z (positive down through the disk).
//
// Coupling (docs/vortex_wake.md): per outer iteration the periodic solution gives the bound circulation
// Gamma = 0.5 U c cl / (Omega R^2) of every station on its azimuth grid (tip loss off: the wake has it),
// update() returns lambda_i (and the full induced velocity) at those stations, and the residuals say how
// much the wake and its inflow changed; iterate until the periodic solution, the trim and these residuals
// have converged together. For a fixed geometry and roll-up the induced velocity is linear in the
// circulation: lambda_influence() gives that map, so that the coupling can solve loads and inflow together
// by Newton with the wake frozen and update the wake in an outer loop (as CAMRAD II does).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/aero/inflow.hpp"
#include "cbm/aero/wake_kernel.hpp"

namespace cbm::aero {

/// Geometry of the prescribed wake (and the start of the free wake).
enum class PrescribedWake {
  Automatic,  // Rigid (see docs/vortex_wake.md: Landgrebe's geometry with this lifting line under-predicts
              // the induced power of the UH-60A-like rotor, kappa 0.74)
  Landgrebe,  // Landgrebe (1972) tip-vortex contraction and descent; hover only
  Rigid,      // helix carried by the free stream and the momentum (Glauert) inflow, no contraction
};
/// The name used in files and messages: "automatic", "landgrebe", "rigid".
const char* to_string(PrescribedWake p);

/// How the free wake moves its near wake (the ages up to near_wake_deg).
enum class NearWake {
  Carried,  // with the free stream and the momentum inflow, as the inboard lines (robust: a blade-vortex
            // passage at the lifting line does not shake the tip vortex's release)
  Edge,     // with the induced velocity at the lifting-line edge where each marker was shed
};
/// The name used in files and messages: "carried", "edge".
const char* to_string(NearWake n);

/// The `inflow` block of `model: vortex_wake` (first four keys) and the solver settings.
struct WakeSpec {
  bool free = true;                 // `free`: relax to the force-free geometry (false: prescribed geometry)
  int turns = 4;                    // `turns`: revolutions of wake computed behind each blade [-]
  double azimuth_step_deg = 10.0;   // `azimuth_step_deg`: step in time and wake age [deg]; divides 360/N
  double core_radius_chords = 0.1;  // `core_radius_chords`: tip-vortex core radius at the blade [tip chords]

  // Solver settings (documented defaults; not rotor-file keys).
  PrescribedWake prescribed = PrescribedWake::Automatic;
  NearWake near_wake = NearWake::Carried;  // free wake: how the near wake moves
  double prescribed_ct = 0.0;              // CT of the prescribed geometry's constants (Landgrebe's descent, the
                                           // rigid wake's momentum inflow); 0: the CT of the circulation [-]
  double near_wake_deg = 30.0;             // extent of the full trailed + shed lattice behind the blade [deg]
  int inboard_lines = 4;                   // lines carrying the inboard trailed sheet in the far wake [-]
  double far_wake_radii = 10.0;            // straight continuation of the lines beyond `turns`, to this distance
                                           // from the hub [R]; 0: none
  int far_wake_max_turns = 40;             // the continuation stops after this many more revolutions [-]
  int extension_step_factor = 3;           // the continuation's segments span this many azimuth steps [-]
  double growth_coefficient = 2e-4;        // a1 of the core growth delta = 1 + a1 Gamma_v / nu [-]
  int max_iterations = 100;                // relaxation iterations per update (free wake) [-]
  double relaxation = 0.5;                 // fraction of the computed geometry change applied per iteration [-]
  double convection_core_segments = 0.5;   // free wake: every wake segment that moves the markers has a core
                                           // of at least this fraction of its length (core overlap; without it
                                           // the forward-flight wake keeps a limit cycle, docs/vortex_wake.md) [-]
  double tolerance = 1e-3;                 // RMS change at convergence of the markers within settle_radius [R]
  double settle_radius = 1.5;              // markers farther from the hub do not count in the residual [R]
  int far_field_refresh = 3;               // velocities from wake older than one revolution are recomputed every
                                           // this many iterations (and always on the last) [-]
  double memory_limit_mb = 4096.0;         // a wake needing more is refused before it is allocated [MB]
  int jobs = 0;                            // threads (cbm::parallel_for); 0: cbm::default_jobs()
};

/// Checks the keys of a spec: turns >= 1 and <= kMaxTurns, a positive step that divides 360 deg / blades
/// and is at most kMaxStepDeg, a core radius in (0, 1] chords, and the solver settings. Throws cbm::
/// InputError(source, "inflow.<key>", problem) naming the key. chord_over_radius is the tip chord over R.
void validate(const WakeSpec& spec, double chord_over_radius, int blades, const std::string& source);

inline constexpr int kMaxTurns = 100;        // longest computed wake [revolutions]
inline constexpr double kMaxStepDeg = 30.0;  // coarser steps do not follow the helix (chord error 3.4 %)

/// What the wake needs of the rotor.
struct WakeRotor {
  int blades = 1;
  double radius_m = 1.0;                      // R [m]: the length scale
  double tip_chord_m = 0.1;                   // chord at the tip [m]: the core radius scale
  double tip_speed_m_s = 200.0;               // Omega R [m/s]: with nu, the core growth
  double kinematic_viscosity_m2_s = 1.46e-5;  // nu of the air [m^2/s] (1.789e-5 Pa s / 1.225 kg/m^3)
  double twist_deg = 0.0;                     // linear twist root to tip, for Landgrebe's constants [deg]
};

/// The lifting line as the coupling has it at one iteration.
struct LiftingLine {
  std::vector<double> r;  // station radii r / R, strictly increasing, inside (root, tip) [-]
  double root = 0.0;      // r / R where the lifting surface (and the trailed sheet) begins [-]
  double tip = 1.0;       // r / R of the blade tip [-]
  /// Bound circulation Gamma / (Omega R^2), one matrix per lifting line (1: identical blades, blade 0;
  /// N: one per blade), rows the coupling's azimuths psi_j = 2 pi j / rows of blade 0, columns stations.
  std::vector<Eigen::MatrixXd> gamma;
  /// Optional positions of the lifting-line points (deflected blade), hub frame on R: per lifting line,
  /// per azimuth, 3 x stations. Empty: the straight radial line (r cos psi_k, r sin psi_k, 0) of each blade.
  std::vector<std::vector<Eigen::Matrix3Xd>> position;
};

/// How the wake changed in one update.
struct WakeResiduals {
  double geometry = 0.0;        // RMS change of the markers within settle_radius, last relaxation iteration [R]
  double geometry_max = 0.0;    // largest change of those markers in that iteration [R]
  double geometry_all = 0.0;    // RMS change of every marker in that iteration [R]
  double induced = 0.0;         // largest change of lambda_i at the lifting line since the last update [-]
  int iterations = 0;           // relaxation iterations of this update
  bool converged = true;        // the free wake met `tolerance` (always true for a prescribed wake)
  std::vector<double> history;  // `geometry` of every relaxation iteration of this update [R]
};

/// The induced velocity at the lifting line, on the coupling's grid.
struct WakeInflow {
  /// Per lifting line (1 or N), per azimuth of the coupling's grid: 3 x stations, induced velocity in the
  /// hub frame [Omega R].
  std::vector<std::vector<Eigen::Matrix3Xd>> velocity;
  /// Per lifting line: azimuths x stations, lambda_i = -v_z [-].
  std::vector<Eigen::MatrixXd> lambda_i;
  double ct = 0.0;  // thrust coefficient of the circulation (Kutta-Joukowski, rigid rotor plane) [-]
  int blades = 1;   // N
  WakeResiduals residuals;

  /// lambda_i of blade k (0 .. N-1) at coupling azimuth index j: identical blades shift blade 0 by
  /// j + k rows / N (rows a multiple of N), dissimilar blades give their own.
  double lambda(int blade, int azimuth, int station) const;
};

/// One vortex line of the picture and wake.json: points in the hub frame [R] from the blade backwards.
struct WakeLine {
  std::vector<Vector3d> points;
  std::vector<double> age_deg;  // wake age of each point [deg]
  std::vector<double> core;     // core radius at each point [R]
  std::vector<bool> extension;  // true for the straight continuation beyond `turns`
};

/// The wake of every blade at time psi = 0 (blade 0 over the tail).
struct WakeGeometry {
  int blades = 0;
  double radius_m = 1.0;                            // R, to give wake.json metres
  double tip_speed_m_s = 1.0;                       // Omega R, to give wake.json circulation in m^2/s
  double core_radius = 0.0;                         // core radius at the blade [R]
  std::vector<WakeLine> tip;                        // per blade: near-wake tip edge then the rolled-up tip vortex
  std::vector<std::vector<WakeLine>> inboard;       // per blade: the inboard far-wake lines
  std::vector<std::vector<Vector3d>> lifting_line;  // per blade: the lifting-line edges
  double contraction = 0.0;                         // radius of the tip vortex one revolution behind its blade [R] (hover)
  double mu = 0.0;                                  // advance ratio of the last update [-]
  double tip_strength = 0.0;                        // mean tip-vortex circulation [Omega R^2]
  bool free = true;
  int turns = 0;
  double azimuth_step_deg = 0.0;
  WakeResiduals residuals;  // of the last update
};

/// The vortex wake of a rotor, kept between the coupling's iterations (the free geometry starts each
/// update from the last one).
class VortexWake {
 public:
  /// Checks spec (validate) and rotor; no allocation until the first update.
  VortexWake(const WakeSpec& spec, const WakeRotor& rotor, std::string source = "");
  ~VortexWake();
  VortexWake(VortexWake&&) noexcept;
  VortexWake& operator=(VortexWake&&) noexcept;

  /// One wake solution for the lifting line's circulation and the flow (mu, lambda_free of the shaft
  /// frame): the prescribed geometry, or the free geometry relaxed from the last one (at most
  /// max_iterations); then the induced velocity at every station. Throws cbm::InputError for inconsistent
  /// inputs (sizes, non-finite values, stations outside (root, tip), mu > 0 on one azimuth) and before
  /// allocating a wake larger than memory_limit_mb.
  const WakeInflow& update(const LiftingLine& line, const RotorFlow& flow);

  /// The linear map of the last update's wake, geometry and roll-up held (the peak panel, the groups of
  /// the inboard lines and the release points of the far lines as they are): lambda_i at every station and
  /// azimuth of the coupling's grid from the circulation there, lambda = C gamma with both indexed
  /// (line * azimuths + j) * stations + i. C times the last update's circulation is its lambda_i (to
  /// round-off: the update leaves out segments below 1e-12 of the peak circulation). For the coupling's
  /// Newton iterations (CAMRAD II's wake influence coefficients): d lambda_i / d Gamma with the wake frozen.
  /// Throws cbm::InputError before the first update, and when C would exceed memory_limit_mb.
  Eigen::MatrixXd lambda_influence() const;
  /// The same into C, whose storage is reused when it has the size (a coupling that refreshes the map).
  void lambda_influence(Eigen::MatrixXd& C) const;

  /// The geometry of the last update (empty before the first).
  WakeGeometry geometry() const;
  /// The spec the wake was built from.
  const WakeSpec& spec() const { return spec_; }
  /// The rotor the wake was built for.
  const WakeRotor& rotor() const { return rotor_; }

  /// Markers and segments a wake of this spec needs for `stations` stations on `lifting_lines` lines,
  /// axisymmetric (hover, one time slice) or not, and the bytes they take (the estimate the memory check
  /// uses; bench/bench_wake.cpp compares it with the measured peak).
  struct Size {
    long long markers = 0;
    long long segments = 0;
    long long bytes = 0;
  };
  /// The estimate for `blades` blades and `lifting_lines` lifting lines (1: identical blades; N: dissimilar) of
  /// `stations` stations each; `axisymmetric`: one time slice (hover) instead of one per azimuth step.
  static Size size(const WakeSpec& spec, int blades, int lifting_lines, int stations, bool axisymmetric);

 private:
  struct State;
  WakeSpec spec_;
  WakeRotor rotor_;
  std::string source_;
  std::unique_ptr<State> state_;
};

}  // namespace cbm::aero
