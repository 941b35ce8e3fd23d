#pragma once
// Periodic (steady-flight) response of an N-bladed rotor by harmonic balance, with the inflow states
// and the trim controls solved together with the blade response in one Newton iteration.
//
// Unknowns: the Fourier coefficients of the modal coordinates (harmonics 0..H), of the inflow states
// (harmonics 0, N, 2N, ... <= H: with identical blades the inflow seen from the hub repeats N times
// per revolution; algebraic models keep the mean only) and the controls being trimmed. Residuals:
// the Galerkin projections of the modal equations (modal_model.hpp) and of the inflow state
// equations (inflow.hpp) on those harmonics, evaluated on a uniform azimuth grid of blade 0 (the
// other blades are blade 0 shifted by 2 pi k / N, so the inflow forcing at psi_j sums blade 0 at
// psi_j + 2 pi k / N), and the trim targets.
//
// Dissimilar blades (a BladeAero per blade): every blade has its own modal harmonics, evaluated at
// its own azimuth psi_j + 2 pi k / N at time point j; the inflow states carry every harmonic 0..H
// (the wake no longer repeats N times a revolution), their forcing and the rotor means sum the
// blades at the same time point. Jacobian: exact for the linear structure and the
// harmonic structure, station-local finite differences for the aerodynamics (blade_aero.hpp), whole-
// residual finite differences for the controls. Newton steps are damped by a backtracking line search.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "blade_aero.hpp"
#include "cbm/dyn/flight_spec.hpp"

namespace cbm::dyn::detail {

/// What the trim holds fixed (targets) and which controls it moves.
struct TrimProblem {
  TrimType type = TrimType::None;
  double ct = 0.0;                 // thrust coefficient target (WindTunnel, Moments, hover ct)
  double roll = 0.0, pitch = 0.0;  // Moments: hub Mx, My targets [N m]
  double weight = 0.0;             // Propulsive: [N]
  double drag_area = 0.0;          // Propulsive: [m^2]
  bool collective_only = false;    // thrust target with the collective alone (hover)
  double flap_span = 1.0;          // R - e for the tip-path-plane angles [m]
};

/// The airframe the hub sits on (`cbm flight --coupled`): its modes without the blades, mass-
/// normalised (generalised mass 1 kg), with their shapes at the hub in the model's hub frame. Their
/// harmonics (those the hub loads carry: N, 2N, ... for identical blades, every one otherwise) become
/// unknowns of the periodic solution, driven by the blades' root loads (force summation); the hub's
/// motion drives the blades as the base motion of their roots (HubMotion). The mean is held at zero:
/// the steady hub load is the aircraft's weight and trim, not the airframe's vibration.
struct AirframeCoupling {
  Eigen::VectorXd omega;                         // natural frequency of each mode [rad/s]
  Eigen::VectorXd zeta;                          // critical damping ratio [-]
  Eigen::Matrix<double, 6, Eigen::Dynamic> hub;  // x, y, z [m], rx, ry, rz [rad] per unit coordinate
  bool aerodynamics = true;                      // the air sees the hub's motion (HubMotion::aero)
};

struct PeriodicOptions {
  int harmonics = 10;         // H
  int samples = 0;            // azimuth points; 0: sample_count(H, N)
  bool axisymmetric = false;  // hover: a steady blade (H = 0); the inflow patterns that turn with the blades kept
  double tolerance = 1e-9;    // scaled Newton step: tip displacement / R, inflow, controls [rad]
  int max_iterations = 40;
};

struct PeriodicSolution {
  Eigen::MatrixXd E;  // modal harmonics of blade 0 (n x coefficients)
  /// Dissimilar blades: the modal harmonics of blades 1..N-1 (empty: identical blades).
  std::vector<Eigen::MatrixXd> E_rest;
  Eigen::MatrixXd X;  // inflow harmonics (states x coefficients)
  /// Coupled airframe: its modal harmonics (modes x coefficients of PeriodicProblem::airframe_basis;
  /// the mean stays 0) [kg^0.5 m]; empty: the hub is fixed.
  Eigen::MatrixXd A;
  Controls c;
  bool converged = false;
  int iterations = 0;
  double step = 0.0;           // last scaled Newton step
  double residual = 0.0;       // scaled residual norm (all equations)
  double trim_residual = 0.0;  // largest scaled trim residual
};

/// The factorised Newton Jacobian. With dissimilar blades the blades' structure blocks couple to one
/// another only through the inflow and the controls (the border), so each block is factorised alone
/// and the border through its Schur complement: N factorisations of one blade's size instead of one
/// of N times it (about N^2 times fewer operations for a small border); with one block, a plain LU.
class JacobianLU {
 public:
  /// J with diagonal blocks starting at `starts` (the blades), the border from `border` on.
  void compute(const Eigen::MatrixXd& J, const std::vector<int>& starts, int border);
  Eigen::VectorXd solve(const Eigen::VectorXd& r) const;
  Eigen::Index rows() const { return n_; }

 private:
  Eigen::Index n_ = 0;
  std::vector<int> starts_;
  int border_ = 0;
  Eigen::PartialPivLU<Eigen::MatrixXd> full_;              // one block: J itself
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> blk_;  // the blades' blocks A_b
  Eigen::MatrixXd Y_;                                      // A^-1 C (C: the blocks' border columns)
  Eigen::MatrixXd R_;                                      // the border rows over the blocks
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;             // S - R A^-1 C
};

/// The discretised problem of one condition.
class PeriodicProblem {
 public:
  PeriodicProblem(const BladeAero& blade, int blades, const TrimProblem& trim, const PeriodicOptions& options);
  /// Dissimilar blades: one BladeAero per blade (blades.size() == N); one entry: identical blades.
  PeriodicProblem(std::vector<BladeAero> blades, int N, const TrimProblem& trim, const PeriodicOptions& options);

  /// Azimuth points of the problem's grid for these options, blades and inflow model.
  static int grid_points(const PeriodicOptions& o, int blades, const InflowModel& inflow, bool dissimilar = false);

  const FourierBasis& basis() const { return basis_; }
  const FourierBasis& inflow_basis() const { return xbasis_; }
  const FourierBasis& airframe_basis() const { return qbasis_; }

  /// Puts the hub on an airframe (before initial()); its modes' shapes must have 6 rows.
  void set_airframe(AirframeCoupling airframe);
  bool coupled() const { return air_.has_value(); }
  const AirframeCoupling& airframe() const { return *air_; }
  /// The hub's motion for airframe coordinates q and their first and second derivatives in psi.
  HubMotion hub_motion_of(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) const;
  /// The hub's motion at time psi / Omega of a coupled solution (blade 0 at azimuth psi).
  HubMotion hub_motion(const PeriodicSolution& s, double psi) const;
  int blades() const { return blades_; }
  /// True when every blade is solved (blade_differences), false when blade 0 stands for all.
  bool dissimilar() const { return blade_.size() > 1; }
  /// Blade b's evaluation (0 when the blades are identical).
  const BladeAero& blade(int b = 0) const { return blade_[dissimilar() ? static_cast<std::size_t>(b) : 0]; }
  /// Blade b's modal harmonics in a solution.
  const Eigen::MatrixXd& modal(const PeriodicSolution& s, int b) const {
    return b == 0 || !dissimilar() ? s.E : s.E_rest[static_cast<std::size_t>(b - 1)];
  }

  /// A first state: zero response, the inflow of momentum theory at ct_guess, the given controls.
  PeriodicSolution initial(const Controls& c, double ct_guess) const;
  /// Newton from `start` (its sizes must match this problem).
  /// Newton from `start` (its sizes must match this problem). keep_jacobian: start with the
  /// factorised Jacobian of the last solve of this problem, when there is one (the delta-airloads
  /// iteration solves nearby problems over and over; a Jacobian that stops giving good steps is
  /// refreshed as within one solve).
  PeriodicSolution solve(PeriodicSolution start, bool keep_jacobian) const;
  PeriodicSolution solve(PeriodicSolution start) const { return solve(std::move(start), false); }

  /// Blade b (0 when identical) at grid point j of a solution: at azimuth psi_j + 2 pi b / N, with the
  /// inflow states of time point j and its pitch offset in the controls.
  InstantState instant(const PeriodicSolution& s, int j, int b = 0) const;
  /// The same at any azimuth psi of blade 0.
  InstantState instant_at(const PeriodicSolution& s, double psi, int b = 0) const;

  /// Unsteady increments of the section coefficients, frozen: deltas[b nt + j][i] at grid point j and
  /// station i of solved blade b (unsteady_sections.hpp); the evaluation adds them to the static
  /// coefficients (empty: none).
  void set_coefficient_increments(std::vector<std::vector<AirfoilCoefficients>> deltas);
  const std::vector<std::vector<AirfoilCoefficients>>& coefficient_increments() const { return deltas_; }

  /// Rotor-level means of a solution (from the aerodynamic loads, which carry the means exactly).
  struct Means {
    double thrust = 0.0;                             // hub Fz [N]
    double torque = 0.0;                             // shaft torque the rotor needs, -Mz of the air on the rotor [N m]
    Vector3d force = Vector3d::Zero();               // hub frame [N]
    Vector3d moment = Vector3d::Zero();              // hub frame, about the hub centre [N m]
    double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;  // tip-path plane [rad]
  };
  Means means(const PeriodicSolution& s) const;

 private:
  struct Evaluation;
  Evaluation evaluate(const PeriodicSolution& s, bool jacobian) const;
  Eigen::VectorXd residual(const PeriodicSolution& s, const Evaluation& ev) const;
  Eigen::VectorXd residual(const PeriodicSolution& s) const;
  /// The Newton Jacobian at s (ev: its evaluation with the derivatives, R: its residual).
  Eigen::MatrixXd jacobian(const PeriodicSolution& s, const Evaluation& ev, const Eigen::VectorXd& R) const;
  /// Coupled problems: the airframe's rows in the blade and inflow unknowns (airframe_rows), the
  /// columns of its unknowns (airframe_columns) and its own modal equations.
  /// dt: d(trim residual) / d(rotor means) (trim_sensitivity; empty without trim).
  void airframe_jacobian(const PeriodicSolution& s, const Evaluation& ev, const Eigen::MatrixXd& dt, Eigen::MatrixXd& J) const;
  void airframe_rows(const PeriodicSolution& s, const Evaluation& ev, Eigen::MatrixXd& J) const;
  void airframe_columns(const PeriodicSolution& s, const Evaluation& ev, const Eigen::MatrixXd& dt, Eigen::MatrixXd& J) const;
  /// d(trim residual) / d(rotor means) at ev (controls x means).
  Eigen::MatrixXd trim_sensitivity(const PeriodicSolution& s, const Evaluation& ev) const;
  /// The inertial parts' derivatives in the hub's motion at grid point j of blade b: the modal force
  /// (n rows) and the root load (6 rows) in the rotating components of the hub's acceleration a,
  /// angular velocity w and its rate dw (3 columns each), at that instant's state.
  struct MotionDerivatives {
    Eigen::MatrixXd Q_a, Q_w, Q_dw, R_a, R_w, R_dw;
  };
  MotionDerivatives motion_derivatives(const PeriodicSolution& s, int j, int b) const;
  Eigen::VectorXd weights() const;  // residual scaling
  std::vector<int> unknown_controls() const;
  void apply(PeriodicSolution& s, const Eigen::VectorXd& dz, double a) const;
  double step_norm(const Eigen::VectorXd& dz) const;

  int solved() const { return static_cast<int>(blade_.size()); }  // blades with their own unknowns
  Eigen::MatrixXd& modal(PeriodicSolution& s, int b) const { return b == 0 ? s.E : s.E_rest[static_cast<std::size_t>(b - 1)]; }

  std::vector<BladeAero> blade_;  // one, or one per blade
  int blades_;
  TrimProblem trim_;
  PeriodicOptions opt_;
  FourierBasis basis_, xbasis_;
  std::vector<int> n_;                       // modes of each solved blade
  std::vector<int> offset_;                  // where each solved blade's unknowns start (harmonic-major blocks)
  int ns_ = 0, nx_ = 0;                      // structure unknowns of all solved blades; inflow states
  std::vector<Eigen::VectorXd> mode_scale_;  // per solved blade: scaled size of each mode (tip displacement / R, rotation)
  std::vector<std::vector<AirfoilCoefficients>> deltas_;  // [blade, grid point][station]; empty: quasi-steady
  std::vector<IncrementSource> sources_;                  // one per grid point, over deltas_
  FourierBasis qbasis_;                                   // the airframe's harmonics
  std::optional<AirframeCoupling> air_;
  int na_ = 0;                          // airframe unknowns (modes x qbasis_ coefficients)
  Eigen::VectorXd air_scale_;           // scaled size of each airframe mode (hub translation / R, rotation)
  Eigen::VectorXd air_mean_stiffness_;  // the mean rows' coefficient: max(omega^2, (lowest harmonic Omega)^2) [1/s^2]
  /// The inertial root load's derivatives in eta, eta' and eta'' (d/dpsi) of blade b about its mean
  /// state in s: the airframe rows' dependence on the blade unknowns (the residual is exact).
  struct RootDerivatives {
    Eigen::MatrixXd eta, deta, eta2;
  };
  RootDerivatives root_derivatives(const PeriodicSolution& s, int b) const;
  HubMotion hub_motion(const PeriodicSolution& s, const Eigen::RowVectorXd& B, const Eigen::RowVectorXd& B1,
                       const Eigen::RowVectorXd& B2) const;
  mutable JacobianLU lu_;  // the last factorised Jacobian
  mutable bool have_lu_ = false;
};

}  // namespace cbm::dyn::detail
