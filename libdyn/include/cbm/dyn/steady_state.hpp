#pragma once
// Steady centrifugal state of a blade at rotor speed Omega and the linearisation about it.
//
// The blade is a geometrically exact (Reissner/Simo) beam on the same three-node mesh as the linear
// model: nodal DOFs are the total displacement u and the total rotation vector psi (rotating-frame
// components) of each node; the section frame is exp(hat psi) times its undeformed frame, psi is
// interpolated with the displacement shape functions. Strains (rotating-frame components)
//   Gamma = R(psi)' x' - t,   kappa = T(psi)' psi'    (T: tangent of the exponential map)
// enter 1/2 eps' S eps with the full 6x6 section stiffness (two-point integration, as the linear
// element). The centrifugal field is the conservative potential
//   V = -Omega^2/2 int rho |P (x + R d0)|^2,   P = diag(1, 1, 0),
// of every material point (offsets d0 rotate with the section: mass-centre offsets, rotary inertia),
// so the steady equations are grad(U + V) = 0, solved by Newton with load stepping on Omega^2. The
// tangent stiffness at the solution holds the elastic stiffness of the deformed blade, the geometric
// stiffness of all steady stress resultants (tension, shear, moments), spin softening and the
// propeller moments. Mass and Coriolis matrices are taken about the deflected blade too.
//
// For a blade whose steady state is pure extension (straight radial axis, no offsets, no precone)
// the result is the linear model of beam_system.hpp (up to the axial stretch F/EA); with Omega -> 0
// both coincide exactly.
#include <vector>

#include <Eigen/Core>

#include "cbm/dyn/beam_system.hpp"

namespace cbm::dyn {

/// Which steady state the free vibration is linearised about.
enum class SteadyModel {
  Linear,     // undeformed blade, tension from equilibrium (K + Omega^2 Kc of beam_system.hpp)
  Nonlinear,  // deflected blade from the geometrically exact steady solution
};

struct SteadyOptions {
  // Newton iterations per load step. A large rigid rotation of a stiff blade takes ~8 from rest:
  // the first steps rotate the sections but stretch the axis (linearised translations), the next
  // ones take the stretch out again; from a nearby speed it takes 1-3.
  int max_iterations = 20;
  double tolerance = 1e-9;        // residual, relative to the centrifugal load (max norm) [-]
  double step_tolerance = 1e-12;  // or: last Newton correction, per blade length or in rad [-]
  int max_bisections = 12;        // halvings of a load step (in Omega^2) before giving up
  double max_rotation = 3.0;      // a Newton iterate beyond this section rotation diverged [rad]
};

/// Loads besides the centrifugal field that a steady state carries: what the aeroelastic analysis
/// linearises about (the mean aerodynamic loads of a revolution and the collective pitch).
struct SteadyLoads {
  /// Nodal loads on the free DOFs, fixed in the rotating frame (dead loads) [N, N m]; empty: none.
  Eigen::VectorXd dead;
  /// Rotation of the pitch link's hub end (the control pitch), nose up [rad]: the torsion spring of
  /// the pitch bearing pulls the blade toward it.
  double pitch_control = 0.0;
  bool empty() const { return dead.size() == 0 && pitch_control == 0.0; }
};

/// Per stiffness point, the derivative of the strains (rotating-frame components, as
/// QuadraturePoint::B) with respect to the element DOFs.
using StrainOperators = std::vector<Eigen::Matrix<double, 6, 18>>;

struct SteadyState {
  double omega = 0.0;                // rotor speed [rad/s]
  SteadyLoads loads;                 // the loads besides the centrifugal field it carries
  Eigen::VectorXd q;                 // total nodal (u [m], psi [rad]) per DOF
  SparseMatrix K;                    // tangent stiffness at q, incl. springs and centrifugal terms [N/m ...]
  StrainOperators strain_operators;  // at q, per sys.stiffness_points entry
  int iterations = 0;                // Newton iterations, all load steps
  int load_steps = 0;                // load steps taken
  std::vector<double> residuals;     // relative residual before each iteration of the last load step [-]
  std::vector<double> corrections;   // each Newton correction of the last load step: largest
                                     // translation per blade length or rotation [rad] [-]
};

/// Steady state at omega [rad/s] under the centrifugal field and `loads` (none if null); `start` (a
/// state at another speed or with other loads) seeds the continuation, and `guess` (a prediction of q,
/// e.g. extrapolated over a speed sweep) is the first iterate of the first load step instead of
/// start->q. The load steps move Omega^2 and the loads together from the start's to the target's.
/// Throws cbm::NumericalError naming the speed and the residual if Newton does not converge.
SteadyState solve_steady_state(const BeamSystem& sys, double omega, const SteadyOptions& options = {},
                               const SteadyState* start = nullptr, const Eigen::VectorXd* guess = nullptr,
                               const SteadyLoads* loads = nullptr);

/// Loads the hub exerts on the blade at its root in a steady state, rotating-frame components: force
/// [N] and moment about the root point of the undeformed axis [N m]. They are the reactions of the
/// DOFs fixed to the hub (elastic forces and centrifugal loads of the elements attached to them, and
/// hinge or pitch-link springs to the hub), so they close the equilibrium of the whole blade: with
/// nothing but centrifugal loads, force = -(total centrifugal force) and the moment balances theirs.
/// The moment is exact for a clamped root; at a hinge on the root that has rotated, the locked
/// components are the generalised forces of the rotation vector (first order in the hinge angle).
struct RootLoads {
  Vector3d force = Vector3d::Zero();   // [N]; -force is the pull of the blade on the hub
  Vector3d moment = Vector3d::Zero();  // [N m]
};
/// The root loads of `steady` on sys; InputError when the state does not belong to this blade model.
RootLoads root_loads(const BeamSystem& sys, const SteadyState& steady);

/// Steady stress resultants at one stiffness point (two per element, the points where the reduced
/// integration samples the strains, which is where they are most accurate).
struct SectionLoads {
  int element = 0;
  double s = 0.0;                        // arc length from the root, undeformed [m]
  Vector3d position = Vector3d::Zero();  // deflected axis point, rotating frame [m]
  Vector6d section = Vector6d::Zero();   // (F1, F2, F3, M1, M2, M3) in the deflected section frame
                                         // (VABS order) [N, N m]: what the outboard part exerts on the
                                         // inboard part (F1 > 0 tension)
  Vector3d force = Vector3d::Zero();     // the same force, rotating-frame components [N]
  Vector3d moment = Vector3d::Zero();    // the same moment about `position`, rotating frame [N m]
};
/// In sys.stiffness_points order (root to tip).
std::vector<SectionLoads> steady_section_loads(const BeamSystem& sys, const SteadyState& steady);

/// Mass and Coriolis matrices (per Omega) about the state q, in the DOFs (u, psi).
struct InertiaMatrices {
  SparseMatrix M;
  SparseMatrix G1;
};
/// M and G1 (sys.dofs x sys.dofs; the Coriolis matrix is Omega G1) with the sections, tip body and lumped
/// inertias turned by the rotations of the state q.
InertiaMatrices inertia_at(const BeamSystem& sys, const Eigen::VectorXd& q);

/// Section displacement (u [m], psi [rad]) of node i in the state q (zero for DOFs fixed to the hub).
Vector6d node_state(const BeamSystem& sys, const Eigen::VectorXd& q, int node);

}  // namespace cbm::dyn
