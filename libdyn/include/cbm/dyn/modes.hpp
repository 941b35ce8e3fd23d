#pragma once
// Natural modes of a blade at one rotor speed and the eigen solvers that produce them.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/dyn/beam_system.hpp"
#include "cbm/dyn/steady_state.hpp"

namespace cbm::dyn {

enum class ModeKind { Flap, Lag, Torsion, Axial, Coupled };
/// The name used in files and messages: "flap", "lag", "torsion", "axial", "coupled".
const char* to_string(ModeKind k);

/// Which model of the rotating blade the eigen solution uses.
enum class EigenProblem {
  Gyroscopic,  // with Coriolis coupling (and damping): first-order pencil, complex modes
  Symmetric,   // without Coriolis: K q = omega^2 M q
};

struct Mode {
  double frequency_hz = 0.0;   // damped natural frequency [Hz]
  double per_rev = 0.0;        // frequency / rotor speed [-] (0 at zero speed)
  double damping_ratio = 0.0;  // [-]
  ModeKind kind = ModeKind::Coupled;
  /// Counted within its kind from 1, in ascending frequency among the modes solved at this speed
  /// (label_modes): with `kind` the name "lag 2" that `cbm modes` and the fan plot both print.
  int order = 1;
  /// Shares (flap, lag, torsion, axial; each >= 0, sum 1) of the kinetic energy by the motion that
  /// carries it (flap u3 with theta2, lag u2 with theta3, torsion theta1, axial u1): `kind` is the
  /// motion with at least half, else Coupled (FORMATS.md section 5, "motion_shares").
  std::array<double, 4> motion_share{{0, 0, 0, 0}};
  /// Shares of the strain energy by strain group, hinge and pitch-link springs with their motion
  /// (sum 1; all 0 for a mode without strain energy) ("energy_shares").
  std::array<double, 4> energy_share{{0, 0, 0, 0}};
  /// Shape over all DOFs (real part after phase alignment), M-normalised: shape' M shape = 1 with
  /// the mass matrix of the state the modes are linearised about (inertia_at(sys, steady.q).M).
  Eigen::VectorXd shape;
};

struct Modes {
  double omega = 0.0;  // rotor speed [rad/s]
  EigenProblem problem = EigenProblem::Gyroscopic;
  std::vector<Mode> modes;  // ascending frequency
  int subspace = 0;         // Arnoldi subspace the gyroscopic solve converged with (0: dense or symmetric)
};

struct EigenOptions {
  int modes = 8;
  /// Modes that must converge (0: all `modes`); the fan plot asks for spares it can do without.
  int required = 0;
  EigenProblem problem = EigenProblem::Gyroscopic;
  /// Systems with at most this many DOFs are solved densely (Spectra needs room for its subspace).
  int dense_limit = 60;
  /// Linearise about the deflected blade (default) or the undeformed one.
  SteadyModel steady = SteadyModel::Nonlinear;
  SteadyOptions steady_options{};
  /// Smallest Arnoldi subspace the gyroscopic solver tries (0: its own first choice). The fan plot
  /// passes the one the previous speed converged with, so a blade on which the small first subspace
  /// does not converge pays for that failure once per sweep, not at every speed.
  int subspace = 0;
};

/// Sets each mode's order within its kind (1, 2, ... in the given order, which must be ascending
/// frequency). The one labelling rule of the project: solve_modes applies it to its modes, and the
/// fan plot names each tracked branch by the label of its mode at the speed nearest to nominal, so
/// `cbm modes` and `cbm fanplot` call the same mode the same.
void label_modes(std::vector<Mode>& ascending);

/// How many modes a beam model gives, and how many its mesh resolves.
struct ModeCapacity {
  int available = 0;  // eigenpairs the solvers can return (degrees of freedom less a margin)
  int resolved = 0;   // modes resolved to 1 % even when all are of one bending family (elements / 2)
};
/// The capacity of sys: available = dofs - 3 (at least 0), resolved = elements / 2 (at most available).
ModeCapacity mode_capacity(const BeamSystem& sys);
/// Beam elements that resolve `modes` modes (the inverse of ModeCapacity::resolved).
int elements_for_modes(int modes);

/// Modes at rotor speed omega [rad/s]. Throws cbm::NumericalError if the solver does not converge.
Modes solve_modes(const BeamSystem& sys, double omega, const EigenOptions& options = {});

/// Modes linearised about a steady state (solve_steady_state at its speed); options.steady unused.
Modes solve_modes(const BeamSystem& sys, const SteadyState& steady, const EigenOptions& options = {});

/// Per node (rows) the shape in the section frame: u1 axial, u2 lag, u3 flap, theta1 torsion,
/// theta2, theta3 (columns).
Eigen::MatrixXd shape_in_section_frame(const BeamSystem& sys, const Eigen::VectorXd& shape);

/// Mass-weighted modal assurance criterion of two shapes [-].
double mac(const SparseMatrix& M, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace cbm::dyn
