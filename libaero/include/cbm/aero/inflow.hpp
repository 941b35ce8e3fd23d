#pragma once
// Rotor inflow models (FORMATS.md section 7, `inflow`): prescribed, uniform momentum (Glauert),
// linear (Drees), Pitt-Peters (3 states) and Peters-He finite-state with a chosen number of harmonics.
//
// Conventions (FORMATS.md section 7; Johnson, Rotorcraft Aeromechanics): hub frame x downstream,
// y toward psi = 90 deg (advancing side), z up along the shaft; counterclockwise rotor; azimuth psi of
// a blade measured from downstream. Everything is non-dimensional: velocities on Omega R, radius
// rb = r / R in [0, 1], time psi = Omega t. The induced inflow ratio lambda_i = v_i / (Omega R) is
// positive down through the disk. The free stream enters through RotorFlow: mu = V cos(alpha_s) /
// (Omega R) and lambda_free = -V sin(alpha_s) / (Omega R) (positive down), so the total inflow ratio is
// lambda = lambda_free + lambda_i.
//
// Every model is written the same way so that the periodic solver and the time marching can treat
// them alike: a state vector x (empty for `prescribed`), a forcing vector tau accumulated from the
// blade loads, and the state equations
//     residual(x, dx/dpsi, tau) = M dx/dpsi + g(x) - tau = 0.
// For the algebraic models (uniform, linear) M = 0 and x = (lambda_0): g(x) - tau = 0 is the momentum
// balance 2 lambda_0 sqrt(mu^2 + lambda^2) = CT. For Pitt-Peters and Peters-He, M is the apparent-mass
// matrix and g(x) = V L^-1 x with the mass-flow parameters V and the gain matrix L of the wake skew
// angle, both from the current mean inflow (so g is nonlinear in x).
//
// Model details (sources in libdyn/src/aero/inflow.cpp):
//  - Pitt-Peters: x = (lambda_0, lambda_s, lambda_c), tau = sum dCT (1, rb sin psi, rb cos psi), i.e.
//    (CT, roll moment C_Mx, minus the pitch moment -C_My about +y), the work conjugates of x.
//  - Peters-He: states grouped by harmonic r = 0..harmonics, for each r the cosine states alpha_j^r
//    (j = r+1, r+3, ... <= harmonics + 1) then the sine states beta_j^r: (harmonics+1)(harmonics+2)/2
//    states (1, 3, 6, 10, 15 for 0..4 harmonics). M = K = (2/pi) H_j^r and tau is the right side
//    tau/2 of Peters & He's equations: sum dCT phi_j^r(rb) (1/4, or 1/2 cos r psi, 1/2 sin r psi).
//    The mean inflow of V and chi is lambda_m = sqrt(3) alpha_1^0 (the uniform component).
//  - induced() and add_load() take rb in [0, 1] (else InputError) and allocate nothing.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cbm::aero {

/// VortexWake: the tip-vortex wake (cbm/aero/vortex_wake.hpp). As an InflowModel it is its momentum part,
/// the uniform inflow lambda_0 of Uniform (one state, the same equations): the coupling (libdyn
/// wake_inflow.hpp) adds the wake's induced field less lambda_0, frozen per outer iteration, so that the
/// periodic Newton keeps momentum theory's stiffness of the inflow against the thrust.
enum class InflowKind { Prescribed, Uniform, Linear, PittPeters, PetersHe, VortexWake };
/// The name used in files and messages (FORMATS.md section 7): "prescribed", "uniform", "linear", "pitt_peters",
/// "peters_he", "vortex_wake".
const char* to_string(InflowKind k);

struct InflowSpec {
  InflowKind kind = InflowKind::Uniform;
  double lambda_i = 0.0;  // Prescribed: the induced inflow ratio, uniform over the disk [-]
  int harmonics = 4;      // PetersHe: highest azimuthal harmonic of the inflow expansion [-]
};

struct RotorFlow {
  double mu = 0.0;           // advance ratio V cos(alpha_s) / (Omega R) [-]
  double lambda_free = 0.0;  // -V sin(alpha_s) / (Omega R), positive down [-]
};

class InflowModel {
 public:
  InflowModel(const InflowSpec& spec, int blades);

  /// The spec the model was built from.
  const InflowSpec& spec() const { return spec_; }
  /// Number of states (0 prescribed, 1 uniform and linear, 3 Pitt-Peters, Peters-He by harmonics).
  int size() const;
  /// True when the states obey differential equations (Pitt-Peters, Peters-He).
  bool dynamic() const;
  /// Names of the states for outputs, e.g. "lambda_0", "alpha_1^0", "beta_2^1".
  std::vector<std::string> state_names() const;

  /// Induced inflow ratio (positive down) at rb in [0, 1] and azimuth psi [rad].
  double induced(const Eigen::VectorXd& x, double rb, double psi, const RotorFlow& flow) const;
  /// Mean induced inflow ratio over the disk (area-weighted), for reports [-].
  double mean_induced(const Eigen::VectorXd& x, const RotorFlow& flow) const;

  /// Adds the contribution of one blade load element to the forcing tau (size()): dCT is its thrust
  /// (force along +z, up) over rho pi R^2 (Omega R)^2 [-], at rb and blade azimuth psi [rad]. The
  /// caller sums over all blades and span elements at one instant.
  void add_load(double rb, double psi, double dCT, Eigen::VectorXd& tau) const;

  /// M dx/dpsi + g(x) - tau (size()).
  Eigen::VectorXd residual(const Eigen::VectorXd& x, const Eigen::VectorXd& dx_dpsi, const Eigen::VectorXd& tau,
                           const RotorFlow& flow) const;
  /// The apparent-mass matrix M (zero for the algebraic models) [-].
  const Eigen::MatrixXd& mass() const { return mass_; }

  /// A state for the thrust coefficient ct of a rotor with no moments (uniform momentum inflow at
  /// this flow), a starting point for iterations.
  Eigen::VectorXd initial_state(double ct, const RotorFlow& flow) const;

  /// Flow parameters that g(x) uses at the state x: mean inflow lambda_m (lambda_0, or sqrt(3)
  /// alpha_1^0 for Peters-He), total inflow lambda = lambda_free + lambda_m, V_T = sqrt(mu^2 +
  /// lambda^2), V = (mu^2 + lambda (lambda + lambda_m)) / V_T (0 when V_T = 0) and the skew parameter
  /// X = tan(chi / 2) = mu / (V_T + lambda) of the wake skew chi = atan2(mu, lambda) (X = 0 when mu = 0).
  struct FlowParameters {
    double lambda_m = 0.0, lambda = 0.0, VT = 0.0, V = 0.0, X = 0.0;
  };
  /// The flow parameters (above) at the state x and the free stream `flow` (Prescribed: lambda_m is its lambda_i).
  /// Throws cbm::InputError when x does not have size() entries.
  FlowParameters flow_parameters(const Eigen::VectorXd& x, const RotorFlow& flow) const;
  /// The gain matrix L(X) of the dynamic models (size() x size(), rows: inflow states, columns:
  /// forcing entries), X = tan(chi / 2); empty for the algebraic models. g(x) = V L^-1 x with V the
  /// diagonal of V_T (for lambda_0 or alpha_1^0) and V (all other states).
  Eigen::MatrixXd gain(double X) const;

  /// Largest Peters-He `harmonics` accepted (the shape-function polynomials stay accurate to 1e-10).
  static constexpr int kMaxHarmonics = 12;

 private:
  InflowSpec spec_;
  int blades_ = 1;
  Eigen::MatrixXd mass_;
  // Peters-He: per state its shape-function polynomial phi_j^r(rb) = sum_i coef_[begin + i] rb^(r + 2 i),
  // i < terms, and the area mean of phi_j^0 over the disk (0 for r > 0); filled by the constructor.
  struct Shape {
    int begin = 0;
    int terms = 0;
    double disk_mean = 0.0;
  };
  std::vector<Shape> shape_;
  std::vector<double> coef_;
  // Peters-He: L(X)_kl = gamma_(k, l) (X^pow_a_(k, l) + coef_b_(k, l) X^pow_b_(k, l)) (Peters & He).
  Eigen::MatrixXd gamma_, coef_b_;
  Eigen::MatrixXi pow_a_, pow_b_;
  // Peters-He: (r, j) of each state, cosine (alpha) or sine (beta); filled by the constructor.
  struct StateIndex {
    int r = 0;
    int j = 1;
    bool sine = false;
  };
  std::vector<StateIndex> index_;
};

}  // namespace cbm::aero
