#pragma once
// Time marching of all N blades and the inflow states: the check of the harmonic balance, and the
// manoeuvres. Newmark average acceleration (trapezoidal, second order, no numerical damping) in
// azimuth for every blade's modal equations, the trapezoidal rule for the dynamic inflow states, a
// block Gauss-Seidel iteration between the blades and the inflow at each step (the blades'
// aerodynamic Jacobian refreshed every few steps for the Newton iteration of each blade); algebraic
// inflow (uniform, linear) follows the mean thrust of the last revolution, as the harmonic balance
// keeps its mean only. march_to_periodic: converged when the harmonics of blade 0 change by less
// than the tolerance (scaled tip displacement over R) from one revolution to the next.
//
// A coupled airframe (PeriodicProblem::coupled) marches with the blades: its modal equations by the
// same Newmark rule, driven by the hub loads of all blades (force summation) less their mean (the
// aircraft's weight and trim hold the mean, as the harmonic balance holds the airframe's mean at zero),
// its motion the blades' base motion. The rotor's instantaneous rigid inertia at the hub is carried on
// the airframe's side of each step (the added-mass problem of partitioned solutions: without it the
// sweeps diverge whenever the rotor outweighs the airframe's modal mass) and the sweeps iterate the
// blades, the inflow and the airframe until they agree.
#include <functional>

#include "periodic.hpp"
#include "unsteady_sections.hpp"

namespace cbm::dyn::detail {

struct TimeMarchOptions {
  int steps_per_rev = 360;
  int max_revolutions = 300;
  double tolerance = 1e-7;
  /// Steps between refreshes of each blade's aerodynamic Jacobian (the quasi-steady one, so the Newton
  /// of a step converges linearly however fresh it is; on the UH-60A pull-up every 8 steps costs 9 %
  /// more time than every 32, with the same iterations); a blade whose Newton needed many iterations
  /// refreshes its Jacobian at the next step.
  int jacobian_every = 32;
  /// Gauss-Seidel sweeps blades <-> dynamic inflow per step, at most; 1: staggered (the blades with
  /// the inflow extrapolated from the last steps, then the inflow with their forcing), second order
  /// like the step, at a fraction of the cost.
  int max_sweeps = 20;
};

/// The state of every blade and of the inflow, stepped in azimuth. Steps per revolution: at least
/// 4 N, a multiple of N (the blades then fall on the same grid).
class RotorMarch {
 public:
  /// From rest relative to the steady state (eta = 0) and the problem's initial inflow at ct_guess.
  RotorMarch(const PeriodicProblem& problem, const Controls& c, double ct_guess, const TimeMarchOptions& options,
             const UnsteadySections* sections);
  /// From a periodic solution: every blade's modal state at its azimuth, the inflow states at psi = 0.
  void start_from(const PeriodicSolution& s);

  /// One step to psi + h with the controls and the hub motion at its end (null: none).
  void step(const Controls& c1, const HubMotion* motion1 = nullptr);
  /// Algebraic inflow: the states that balance the given mean forcing (no-op for dynamic inflow).
  void settle_algebraic_inflow(const Eigen::VectorXd& tau_mean);

  int steps() const { return steps_; }
  double h() const { return h_; }
  double psi() const { return psi_; }  // azimuth of blade 0 [rad]
  const Eigen::VectorXd& eta(int blade) const { return eta_[static_cast<std::size_t>(blade)]; }
  const Eigen::VectorXd& tau() const { return tau_; }  // inflow forcing of all blades now
  const Eigen::VectorXd& x() const { return x_; }
  /// The state of a blade now (controls, hub motion and coefficients as at the last step).
  InstantState state(int blade) const;
  /// d^2 eta / dpsi^2 of a blade now.
  const Eigen::VectorXd& accel(int blade) const { return dd_[static_cast<std::size_t>(blade)]; }

  /// Coupled airframe: its modal coordinates now, the hub loads of all blades now (hub frame), and
  /// the airframe switched on (it stays fixed until then) with the mean hub load it does not carry.
  const Eigen::VectorXd& airframe() const { return q_; }
  const Vector6d& hub_loads() const { return hub_; }
  void release_airframe(const Vector6d& mean_hub_load);
  /// The revolution's mean of the airframe's coordinates and rates taken out (its rigid-body modes
  /// would otherwise keep the drift of the start; zero at a periodic state).
  void recentre_airframe(const Eigen::VectorXd& mean_q, const Eigen::VectorXd& mean_dq);

 private:
  InstantState state_at(int blade, double psi, const Eigen::VectorXd& e, const Eigen::VectorXd& de, const Eigen::VectorXd& xs,
                        const Controls& c, const HubMotion* motion) const;
  void initial_accelerations();
  Vector6d hub_loads_of(double psi, const std::vector<Eigen::VectorXd>& e, const std::vector<Eigen::VectorXd>& de,
                        const std::vector<Eigen::VectorXd>& dd, const Eigen::VectorXd& x, const Controls& c,
                        const HubMotion* motion) const;

  const PeriodicProblem& pb_;
  const BladeAero& b_;
  TimeMarchOptions o_;
  int N_ = 0, nx_ = 0, steps_ = 0, j_ = 0;
  double h_ = 0.0, psi_ = 0.0;
  Controls c_;
  const HubMotion* motion_ = nullptr;
  std::vector<Eigen::VectorXd> eta_, deta_, dd_;
  std::vector<Eigen::VectorXd> dd_last_;  // the accelerations of the step before (predictor); empty: none
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu_;
  std::vector<char> stale_;  // per blade: refresh the Jacobian at the next step
  Eigen::VectorXd x_, tau_;
  Eigen::VectorXd x_rate_;               // dx/dpsi of the last step (the inflow predictor)
  Eigen::VectorXd x_rate_last_;          // of the step before
  std::vector<MarchSections> marching_;  // every blade's unsteady sections (empty: quasi-steady)
  // Coupled airframe (empty when the hub is fixed): coordinates, rates and accelerations in psi.
  bool air_on_ = false;
  Eigen::VectorXd q_, dq_, ddq_, ddq_last_;
  Vector6d hub_ = Vector6d::Zero(), hub_mean_ = Vector6d::Zero();
  Eigen::MatrixXd rotor_mass_;                   // the rotor's rigid inertia in the airframe's coordinates [kg]
  Eigen::PartialPivLU<Eigen::MatrixXd> air_lu_;  // the airframe's step matrix, the rotor's inertia included
  HubMotion air_motion_;                         // the hub's motion now
};

struct MarchResult {
  PeriodicSolution
      solution;  // harmonics of blade 0 (of every blade when dissimilar) over the last revolution (truncated to the problem's H)
  int revolutions = 0;
  double change = 0.0;  // last change between revolutions (scaled)
};

/// `sections` (may be null: quasi-steady): the unsteady airfoils, whose states march with every blade.
/// `march` (may be null): the march to continue from (its state is left at the periodic state).
MarchResult march_to_periodic(const PeriodicProblem& problem, const Controls& c, double ct_guess, const TimeMarchOptions& options,
                              const UnsteadySections* sections = nullptr, RotorMarch* march = nullptr);

/// Scale of each mode for the convergence measures: its largest tip-like DOF, displacements over R.
Eigen::VectorXd mode_scales(const BladeAero& b);

}  // namespace cbm::dyn::detail
