#pragma once
// Time marching of all N blades and the inflow states to a periodic state: the check of the harmonic
// balance. Newmark average acceleration (trapezoidal, second order, no numerical damping) in azimuth for
// every blade's modal equations, the trapezoidal rule for the dynamic inflow states, a block Gauss-Seidel
// iteration between the blades and the inflow at each step (the blades' aerodynamic Jacobian refreshed
// every few steps for the Newton iteration of each blade); algebraic inflow (uniform, linear) is
// updated once per revolution from the mean thrust of the last one, as the harmonic balance keeps
// its mean only. Converged when the harmonics of blade 0 change by less than the tolerance (scaled
// tip displacement over R) from one revolution to the next.
#include "periodic.hpp"
#include "unsteady_sections.hpp"

namespace cbm::dyn::detail {

struct TimeMarchOptions {
  int steps_per_rev = 360;
  int max_revolutions = 300;
  double tolerance = 1e-7;
  int jacobian_every = 8;  // steps between refreshes of each blade's aerodynamic Jacobian
};

struct MarchResult {
  PeriodicSolution solution;  // harmonics of blade 0 over the last revolution (truncated to the problem's H)
  int revolutions = 0;
  double change = 0.0;        // last change between revolutions (scaled)
};

/// `sections` (may be null: quasi-steady): the unsteady airfoils, whose states march with every blade.
MarchResult march_to_periodic(const PeriodicProblem& problem, const Controls& c, double ct_guess,
                              const TimeMarchOptions& options, const UnsteadySections* sections = nullptr);

}  // namespace cbm::dyn::detail
