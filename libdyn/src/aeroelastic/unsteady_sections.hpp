#pragma once
// The unsteady airfoils of the lifting line (cbm/aero/unsteady.hpp) coupled to the blade.
//
// Harmonic balance: the sections' periodic response to the motion of a periodic solution (every
// station marched over the revolution on a fine azimuth grid until its state repeats, warm-started
// from the last response), and its increments over the static coefficients at the grid points. The
// periodic problem is then solved with those increments frozen (the quasi-steady Jacobian stays
// exact for the static part), and the two are iterated until the increments settle: the delta-
// airloads coupling of comprehensive codes, which converges to the solution of the coupled blade and
// airfoil equations.
//
// Time marching: every blade's stations carry their state from step to step (MarchSections).
//
// Resolution: the airfoil models are first order in the step (docs/unsteady_aero.md), so each station
// takes sub-steps of at most kMaxSemichords semichords of travel (interpolating its input linearly).
#include <vector>

#include "blade_aero.hpp"
#include "cbm/aero/unsteady.hpp"

namespace cbm::dyn::detail {

class PeriodicProblem;
struct PeriodicSolution;

/// Largest travel of one airfoil step [semichords]: 0.25 keeps the dynamic-stall loops within about
/// 1 % of the converged ones (the step convergence study of docs/unsteady_aero.md).
constexpr double kMaxSemichords = 0.25;
/// The finest periodicity a station's response is marched to: its coefficients at psi = 0 repeat
/// after a revolution to this [-], a hundredth of the coupling's default increment tolerance.
constexpr double kRepeatTolerance = 1e-8;

class UnsteadySections {
 public:
  /// Every station's unsteady airfoil (the model of aero.unsteady with each airfoil's constants);
  /// `source` names the rotor for messages.
  UnsteadySections(const std::vector<AeroStation>& stations, const AeroSpec& aero, const AeroEnvironment& env,
                   const std::string& source);

  aero::UnsteadyModel model() const { return model_; }
  bool active() const { return model_ != aero::UnsteadyModel::QuasiSteady; }
  std::size_t size() const { return airfoils_.size(); }
  const aero::UnsteadyAirfoil& airfoil(std::size_t i) const { return airfoils_[i]; }
  double omega() const { return omega_; }  // rotor speed [rad/s]

  /// Sub-steps of station i for a step of `dpsi` [rad] of azimuth at relative speed `speed` [m/s].
  int substeps(std::size_t i, double speed, double dpsi) const;

  struct Periodic {
    int points = 0;                                             // uniform azimuths over the revolution
    int blades = 1;                                             // solved blades (dissimilar: all), blade-major below
    std::vector<std::vector<aero::UnsteadyCoefficients>> coef;  // [blade, azimuth][station]
    std::vector<std::vector<AirfoilCoefficients>> delta;        // [blade, azimuth][station]: unsteady - static
    std::vector<std::vector<aero::SectionFlow>> flow;           // [blade, azimuth][station]
    int cycles = 0;                                             // largest number of revolutions a station marched
    bool converged = true;                                      // every station's state repeated within the tolerance
  };
  /// The periodic response of every station to the motion of solution s of pb (of every blade's when
  /// they are dissimilar), at `points` uniform azimuths of blade 0 (a multiple of the problem's grid
  /// when the increments feed it back). A
  /// station's response has settled when its coefficients at psi = 0 repeat after a revolution to
  /// `tolerance` [-] (no finer than kRepeatTolerance).
  Periodic periodic(const PeriodicProblem& pb, const PeriodicSolution& s, int points, double tolerance = 0.0);

  /// Every station's state (of every solved blade, blade-major) at psi = 0 after the last periodic
  /// response (empty before the first), and a start for the next one (a neighbouring flight's; one
  /// that does not fit is dropped at the next response).
  const std::vector<aero::UnsteadyState>& warm_states() const { return warm_; }
  void set_warm_states(const std::vector<aero::UnsteadyState>& states) {
    if (!airfoils_.empty() && states.size() % airfoils_.size() == 0) warm_ = states;
  }

  /// The increments at every `every`-th azimuth of a periodic response (the problem's grid), blade by
  /// blade.
  static std::vector<std::vector<AirfoilCoefficients>> increments(const Periodic& p, int every);

 private:
  std::vector<aero::UnsteadyAirfoil> airfoils_;
  std::vector<double> chord_;              // [m]
  std::vector<aero::UnsteadyState> warm_;  // per blade and station: the periodic state at psi = 0 of the last call
  aero::UnsteadyModel model_ = aero::UnsteadyModel::QuasiSteady;
  double omega_ = 0.0;  // [rad/s]
};

/// Weight of the unsteady increment at a section Mach number: the indicial and dynamic-stall models
/// assume a section moving forward through the air, and their coefficients grow as 1 / M where the
/// speed goes through zero (the edge of the reverse-flow region, the root on the retreating side), while
/// the loads there vanish as M^2. Below kQuasiSteadyMach the section is quasi-steady, above
/// kUnsteadyMach fully unsteady, linear in between.
constexpr double kQuasiSteadyMach = 0.15, kUnsteadyMach = 0.25;
inline double unsteady_weight(double mach) {
  if (mach <= kQuasiSteadyMach) return 0.0;
  if (mach >= kUnsteadyMach) return 1.0;
  return (mach - kQuasiSteadyMach) / (kUnsteadyMach - kQuasiSteadyMach);
}

/// The input an unsteady airfoil takes from the lifting line's flow.
inline aero::SectionInput section_input(const aero::SectionFlow& f) { return {f.alpha, f.pitch_rate, f.speed, f.mach}; }

/// Time marching: one blade's stations stepped from their states at the start of a time step to the
/// flow of a trial state at its end (every evaluation of the step's iterations starts again from the
/// start states); commit() makes the last trial the start of the next step.
class MarchSections final : public CoefficientSource {
 public:
  MarchSections(const UnsteadySections& sections, double dpsi) : s_(sections), dpsi_(dpsi) {}
  /// The states at the flow of an instant (no history: the static state there).
  void start(const std::vector<aero::SectionFlow>& flows);
  AirfoilCoefficients at(std::size_t i, const aero::SectionFlow& flow, const AirfoilCoefficients& quasi) const override;
  void commit() {
    state_ = trial_;
    last_ = trial_last_;
  }

 private:
  const UnsteadySections& s_;
  double dpsi_;                                     // azimuth step [rad]
  std::vector<aero::UnsteadyState> state_;          // at the start of the step
  std::vector<aero::SectionFlow> last_;             // the flows there
  mutable std::vector<aero::UnsteadyState> trial_;  // at the end of the step, last evaluation
  mutable std::vector<aero::SectionFlow> trial_last_;
};

}  // namespace cbm::dyn::detail
