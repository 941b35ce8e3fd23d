#pragma once
// The vortex-wake inflow in the periodic solution (`inflow: {model: vortex_wake, ...}`, FORMATS.md
// section 7; the wake itself is libaero's cbm/aero/vortex_wake.hpp).
//
// Offers: WakeCoupling(spec, rotor, ...): the wake of a rotor kept across the conditions of an analysis,
//         its frozen inflow field (the BladeAero's inflow_field), couple(problem, solution) -> the
//         solution with the wake converged, report().
//
// The outer iteration (as CAMRAD II couples its wake to the trim; Johnson, "Rotorcraft Aeromechanics",
// ch. 11): the harmonic balance solves blade response, trim and the inflow model's state with the wake's
// field frozen; the bound circulation of every station on the balance's azimuths gives the wake update
// (free wake: relaxed from the last geometry); the new induced field goes in, and again, until the
// periodic solution, the trim, the induced inflow and the wake geometry have all converged.
//
// The frozen field is the wake's lambda_i less the inflow model's momentum part lambda_0 (InflowKind::
// VortexWake is Uniform's state): lambda = lambda_0(x) + (lambda_wake - lambda_0)_frozen. At the fixed
// point lambda = lambda_wake exactly; in the Newton steps between wake updates the inflow still answers
// a change of thrust as momentum theory does, which is most of the wake's own answer, so the outer
// iteration has to carry only the spanwise and azimuthal redistribution (it converges in a few updates
// where the plain frozen-inflow iteration, without lambda_0, oscillates between thrust and inflow).
#include <memory>
#include <string>
#include <vector>

#include "cbm/aero/vortex_wake.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "inflow_field.hpp"
#include "periodic.hpp"

namespace cbm::dyn::detail {

struct WakeCouplingOptions {
  int max_iterations = 60;          // outer iterations (wake updates) per couple() [-]
  int relaxations_per_update = 10;  // free-wake relaxation iterations per update at most (0: the spec's) [-]
  double tolerance = 1e-4;          // largest inflow change the frozen wake asks for at convergence [-]
  double first_tolerance = 1e-3;    // the same for a WakePass::First, which a relinearisation and a
                                    // WakePass::Again follow [-]
  double relaxation = 1.0;          // largest share of the frozen wake's inflow change taken per update: halved
                                    // whenever the change grows, back up by `regrowth` whenever it shrinks [-]
  double regrowth = 1.25;           // factor on the share after an update that lowered the change [-]
  int influence_refresh = 4;        // the influence map is recomputed every this many updates (and at the
                                    // first of each couple()): it steers the frozen-wake Newton, whose answer
                                    // at the fixed point is the wake's own inflow whatever map steered it [-]
};

/// Which outer iteration of a condition a couple() is.
enum class WakePass { Only, First, Again };

class WakeCoupling {
 public:
  /// root: r / R where the lifting surface begins; source names the rotor file in messages.
  WakeCoupling(const aero::WakeSpec& spec, const aero::WakeRotor& rotor, double root, std::string source,
               WakeCouplingOptions options = {});

  /// The field the evaluations add (null-free; empty until the first update).
  const InflowField* field() const { return &field_; }

  /// The outer iteration on `pb` from `s` (solved with the current field). Returns the last solution;
  /// report() says how it ended (converged false: a residual above its tolerance, or the periodic
  /// solution failing). pass: Only (to `tolerance`), First (to `first_tolerance`: a relinearisation and
  /// an Again follow), Again (the same condition after a relinearisation, to `tolerance`: the report's
  /// iterations, history and time go on).
  PeriodicSolution couple(const PeriodicProblem& pb, PeriodicSolution s, WakePass pass = WakePass::Only);

  const WakeCouplingReport& report() const { return report_; }

  /// Bound circulation Gamma / (Omega R^2) of blade 0's stations at the first `rows` grid azimuths of a
  /// solution: 0.5 U c cl / (Omega R^2) (tip loss off: the wake has it).
  static Eigen::MatrixXd circulation(const PeriodicProblem& pb, const PeriodicSolution& s, int rows);
  /// Thrust coefficient of all blades, the mean over the first `rows` grid azimuths (the inflow model's
  /// forcing of its mean state) [-].
  static double thrust_coefficient(const PeriodicProblem& pb, const PeriodicSolution& s, int rows);

 private:
  aero::VortexWake wake_;
  double root_ = 0.0;
  int jobs_ = 1;  // threads of the influence-map products (the wake's own, its 0 as cbm::default_jobs())
  WakeCouplingOptions opt_;
  InflowField field_;
  Eigen::MatrixXd influence_;    // the wake's influence map of the last refresh (lambda_influence)
  Eigen::MatrixXd last_lambda_;  // the wake's lambda_i of the last update (rows x stations)
  WakeCouplingReport report_;
};

}  // namespace cbm::dyn::detail

namespace cbm::dyn::detail {

/// The wake coupling of a rotor whose inflow is vortex_wake (null otherwise): the wake's view of the
/// rotor (blades, R, tip chord, Omega R, the air's viscosity, twist) from the rotor and its aerodynamics.
/// Azimuths of the harmonic balance with the wake: the wake's own grid (360 deg / azimuth_step_deg,
/// doubled until it holds harmonics H), so that no interpolation stands between the wake's time slices
/// and the periodic solution's (on 32 azimuths against the wake's 36 the frozen-wake Newton of the
/// UH-60A-like rotor at mu 0.3 does not go down). 0 (automatic) when that grid is not a multiple of N.
int wake_grid_points(const aero::WakeSpec& spec, int blades, int harmonics);

std::shared_ptr<WakeCoupling> make_wake_coupling(const RotorModel& rotor, const RotorAero& aero, double omega);

}  // namespace cbm::dyn::detail
