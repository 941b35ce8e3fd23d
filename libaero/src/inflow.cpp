// Rotor inflow models (cbm/dyn/inflow.hpp). Sources:
//  - Uniform momentum (Glauert): 2 lambda_0 sqrt(mu^2 + lambda^2) = CT (Johnson, Rotorcraft
//    Aeromechanics, 2013, ch. 4 and 7).
//  - Linear inflow (Drees 1949, as quoted by Johnson, ch. 7): lambda_i = lambda_0 (1 + kx rb cos psi +
//    ky rb sin psi), kx = (4/3)(1 - cos chi - 1.8 mu^2) / sin chi, ky = -2 mu, chi = atan(mu / lambda).
//    Johnson's azimuth is ours (psi = 0 downstream, counterclockwise), so the signs carry over. With
//    cos chi = lambda / V_T and sin chi = mu / V_T this is kx = (4/3)(X - 1.8 mu V_T), X = tan(chi/2),
//    smooth through hover.
//  - Pitt & Peters, Vertica 5, 1981, with the mass-flow matrix of Peters & HaQuang, JAHS 33(4), 1988:
//    M lambda' + V L^-1 lambda = (CT, C_s, C_c) with V = diag(V_T, V, V),
//    L = [1/2, 0, -(15 pi/64) X; 0, 2 (1 + X^2), 0; (15 pi/64) X, 0, 2 (1 - X^2)]
//    (2 (1 + X^2) = 4 / (1 + cos chi), 2 (1 - X^2) = 4 cos chi / (1 + cos chi)).
//    The diagonal and L_0c are the least-squares fit of the linearised potential flow (see below).
//    Forcing: the first moments of the load, C_s = sum dCT rb sin psi (= roll moment coefficient
//    C_Mx) and C_c = sum dCT rb cos psi (= -C_My, the pitch moment about +y with a minus sign), i.e.
//    the work conjugates of lambda_s and lambda_c. In these variables the coupling is antisymmetric:
//    thrust raises the inflow downstream (lambda_c > 0 for X > 0), load downstream lowers lambda_0.
//    M = diag(8/(3 pi), 16/(45 pi), 16/(45 pi)): 8/(3 pi) is the apparent mass of the uniform inflow
//    mode (impermeable disk), the value of the Peters-He model below; Pitt & Peters 1981 quote
//    128/(75 pi) for their sqrt(1 - rb^2) pressure mode.
//  - Peters-He finite-state wake (Peters & He, JAHS 36(3), 1991; Peters & He, J. Aircraft 32(2),
//    1995): lambda_i = sum_r sum_j phi_j^r(rb) (alpha_j^r cos r psi + beta_j^r sin r psi),
//    K alpha' + V L^-1 alpha = tau / 2 with K = (2/pi) H_j^r, V_1^0 = V_T, V_j^r = V otherwise, and the
//    published forcing tau_n^0c = (1/(2 pi)) sum L_q phi_n^0, tau_n^mc = (1/pi) sum L_q phi_n^m cos(m psi),
//    tau_n^ms = (1/pi) sum L_q phi_n^m sin(m psi), where L_q dr (lift per length on rho Omega^2 R^3,
//    times dr) = pi dCT. Our tau is the published right side tau/2: (1/4) dCT phi for r = 0 and
//    (1/2) dCT phi cos/sin for r > 0. States: r = 0..harmonics, j = r+1, r+3, ... <= harmonics + 1
//    (highest power of rb = harmonics; 4 harmonics -> 15 states as CAMRAD II and DYMORE), the mean
//    inflow lambda_m = sqrt(3) alpha_1^0 (phi_1^0 = sqrt(3)).
//    What the two dynamic models are (checked in tests/aero/test_inflow.cpp by quadrature of the
//    linearised potential flow of the Kinner pressure modes): Peters-He's L is the projection of that
//    flow with the pressure weights P_j^r (axially Gamma_11^00 = 3/4), Pitt-Peters' L its least-squares
//    fit with the inflow shapes (axially 2/3, i.e. momentum theory), except that Pitt-Peters use
//    15 pi/64 also for the thrust-to-lambda_c coupling where the fit gives 3 pi/8. Consequently the
//    steady hover inflow of Peters-He is not exactly momentum theory: with the lowest pressure mode
//    lambda_m^2 = (9/16) CT at every truncation (6.1 % above sqrt(CT/2)).
#include "cbm/aero/inflow.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <fmt/format.h>

#include "inflow_peters_he.hpp"
#include "cbm/error.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::aero {

namespace {

const double kSqrt3 = std::sqrt(3.0);

/// lambda_0 of uniform momentum theory: 2 l sqrt(mu^2 + (lambda_free + l)^2) = ct, by Newton safeguarded
/// with a bracket that starts at l = 0 (F(0) = -ct), so the root of the sign of ct nearest to the
/// normal working state is found also where the curve is not monotone (lambda_free < 0).
double momentum_lambda0(double ct, const RotorFlow& f) {
  if (!std::isfinite(ct) || !std::isfinite(f.mu) || !std::isfinite(f.lambda_free))
    throw InputError("", "inflow", "non-finite thrust coefficient or flow");
  if (ct == 0.0) return 0.0;
  const auto F = [&](double l) { return 2.0 * l * std::hypot(f.mu, f.lambda_free + l) - ct; };
  const auto dF = [&](double l) {
    const double lam = f.lambda_free + l, vt = std::hypot(f.mu, lam);
    return vt > 0.0 ? 2.0 * vt + 2.0 * l * lam / vt : 0.0;
  };
  const double s = ct > 0.0 ? 1.0 : -1.0;
  // A bracket beyond the root: the hover value plus the flow terms, plus 1e-3 so that it is not 0.
  constexpr double kBracketMargin = 1e-3;
  constexpr double kStepRounding = 1e-16;  // Newton stops where its step is the rounding of the root
  double outer = s * (std::sqrt(std::abs(ct) / 2.0) + std::abs(f.lambda_free) + std::abs(f.mu) + kBracketMargin);
  while (s * F(outer) <= 0.0) outer *= 2.0;  // F ~ 2 l^2 grows without bound
  double lo = std::min(0.0, outer), hi = std::max(0.0, outer);
  double l = outer;
  for (int it = 0; it < 200; ++it) {
    const double fl = F(l);
    if (fl == 0.0) return l;
    if ((fl > 0.0) == (F(hi) > 0.0))
      hi = l;
    else
      lo = l;
    const double d = dF(l);
    double next = d != 0.0 ? l - fl / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - l) <= kStepRounding * std::max(1.0, std::abs(l))) return next;  // to round-off
    l = next;
  }
  return l;
}

}  // namespace

const char* to_string(InflowKind k) {
  switch (k) {
    case InflowKind::Prescribed: return "prescribed";
    case InflowKind::Uniform: return "uniform";
    case InflowKind::Linear: return "linear";
    case InflowKind::PittPeters: return "pitt_peters";
    case InflowKind::PetersHe: return "peters_he";
    case InflowKind::VortexWake: return "vortex_wake";
  }
  return "unknown";
}

InflowModel::InflowModel(const InflowSpec& spec, int blades) : spec_(spec), blades_(blades) {
  if (blades < 1) throw InputError("", "blades", fmt::format("{} blades; expected at least 1", blades));
  switch (spec.kind) {
    case InflowKind::Prescribed:
      if (!std::isfinite(spec.lambda_i) || spec.lambda_i < 0.0)
        throw InputError("", "inflow.lambda_i",
                         fmt::format("{} is not a valid induced inflow ratio; expected a finite value >= 0", spec.lambda_i));
      mass_.resize(0, 0);
      return;
    case InflowKind::Uniform:
    case InflowKind::Linear:
    case InflowKind::VortexWake:  // its momentum part (the coupling adds the wake's field)
      mass_ = Eigen::MatrixXd::Zero(1, 1);
      return;
    case InflowKind::PittPeters:
      mass_ = Eigen::Vector3d(8.0 / (3.0 * kPi), 16.0 / (45.0 * kPi), 16.0 / (45.0 * kPi)).asDiagonal();
      return;
    case InflowKind::PetersHe: break;
    default: throw InputError("", "inflow.model", "unknown inflow model");
  }
  const int Q = spec.harmonics;
  if (Q < 0 || Q > kMaxHarmonics)
    throw InputError("", "inflow.harmonics", fmt::format("{} is outside the accepted range 0..{}", Q, kMaxHarmonics));
  // States grouped by harmonic r (ascending, so induced() can step cos(r psi) by recurrence):
  // cosine states j = r+1, r+3, ... then, for r > 0, the sine states with the same j.
  for (int r = 0; r <= Q; ++r)
    for (int sine = 0; sine <= (r > 0 ? 1 : 0); ++sine)
      for (int j = r + 1; j <= Q + 1; j += 2) index_.push_back({r, j, sine == 1});
  const int n = static_cast<int>(index_.size());
  mass_ = Eigen::MatrixXd::Zero(n, n);
  gamma_ = Eigen::MatrixXd::Zero(n, n);
  coef_b_ = Eigen::MatrixXd::Zero(n, n);
  pow_a_ = Eigen::MatrixXi::Zero(n, n);
  pow_b_ = Eigen::MatrixXi::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    const StateIndex& a = index_[k];
    mass_(k, k) = 2.0 / kPi * detail::peters_he_H(a.r, a.j);
    const std::vector<double> c = detail::peters_he_shape_coefficients(a.r, a.j);
    Shape sh{static_cast<int>(coef_.size()), static_cast<int>(c.size()), 0.0};
    if (a.r == 0)  // area mean: int_0^1 rb^q 2 rb drb = 2 / (q + 2)
      for (int i = 0; i < sh.terms; ++i) sh.disk_mean += c[i] * 2.0 / (2.0 * i + 2.0);
    coef_.insert(coef_.end(), c.begin(), c.end());
    shape_.push_back(sh);
    for (int l = 0; l < n; ++l) {
      const StateIndex& b = index_[l];
      if (a.sine != b.sine) continue;  // cosine and sine families do not couple
      gamma_(k, l) = detail::peters_he_gamma(a.r, a.j, b.r, b.j);
      pow_a_(k, l) = a.r == 0 ? b.r : std::abs(b.r - a.r);
      pow_b_(k, l) = b.r + a.r;
      const double alt = std::min(a.r, b.r) % 2 == 0 ? 1.0 : -1.0;
      coef_b_(k, l) = a.r == 0 ? 0.0 : (a.sine ? -alt : alt);
    }
  }
}

int InflowModel::size() const {
  switch (spec_.kind) {
    case InflowKind::Prescribed: return 0;
    case InflowKind::Uniform:
    case InflowKind::Linear:
    case InflowKind::VortexWake: return 1;
    case InflowKind::PittPeters: return 3;
    case InflowKind::PetersHe: return static_cast<int>(index_.size());
  }
  return 0;
}

bool InflowModel::dynamic() const { return spec_.kind == InflowKind::PittPeters || spec_.kind == InflowKind::PetersHe; }

std::vector<std::string> InflowModel::state_names() const {
  switch (spec_.kind) {
    case InflowKind::Prescribed: return {};
    case InflowKind::Uniform:
    case InflowKind::Linear:
    case InflowKind::VortexWake: return {"lambda_0"};
    case InflowKind::PittPeters: return {"lambda_0", "lambda_s", "lambda_c"};
    case InflowKind::PetersHe: break;
  }
  std::vector<std::string> names;
  for (const StateIndex& s : index_) names.push_back(fmt::format("{}_{}^{}", s.sine ? "beta" : "alpha", s.j, s.r));
  return names;
}

namespace {

void check_state(const Eigen::VectorXd& x, int n, const char* what) {
  if (x.size() != n) throw InputError("", "inflow", fmt::format("{} has {} entries; the model has {} states", what, x.size(), n));
}

void check_position(double rb, double psi) {
  if (!(rb >= 0.0 && rb <= 1.0) || !std::isfinite(psi))
    throw InputError("", "inflow", fmt::format("blade position rb = {}, psi = {} outside the disk", rb, psi));
}

}  // namespace

InflowModel::FlowParameters InflowModel::flow_parameters(const Eigen::VectorXd& x, const RotorFlow& flow) const {
  check_state(x, size(), "inflow state");
  FlowParameters p;
  switch (spec_.kind) {
    case InflowKind::Prescribed: p.lambda_m = spec_.lambda_i; break;
    case InflowKind::PetersHe: p.lambda_m = kSqrt3 * x(0); break;  // alpha_1^0 phi_1^0
    default: p.lambda_m = x(0); break;
  }
  p.lambda = flow.lambda_free + p.lambda_m;
  p.VT = std::hypot(flow.mu, p.lambda);
  p.V = p.VT > 0.0 ? (flow.mu * flow.mu + p.lambda * (p.lambda + p.lambda_m)) / p.VT : 0.0;
  // tan(chi/2) = sin chi / (1 + cos chi); V_T > |lambda| whenever mu != 0, so the division is safe.
  p.X = flow.mu == 0.0 ? 0.0 : flow.mu / (p.VT + p.lambda);
  return p;
}

Eigen::MatrixXd InflowModel::gain(double X) const {
  if (spec_.kind == InflowKind::PittPeters) {
    const double c = 15.0 * kPi / 64.0 * X;
    Eigen::Matrix3d L;
    L << 0.5, 0.0, -c, 0.0, 2.0 * (1.0 + X * X), 0.0, c, 0.0, 2.0 * (1.0 - X * X);
    return L;
  }
  if (spec_.kind != InflowKind::PetersHe) return {};
  const int n = size();
  double xp[2 * kMaxHarmonics + 1];  // X^0 .. X^(2 Q): the exponents |m - r|, m, m + r
  xp[0] = 1.0;
  for (int i = 1; i <= 2 * spec_.harmonics; ++i) xp[i] = xp[i - 1] * X;
  Eigen::MatrixXd L(n, n);
  for (int l = 0; l < n; ++l)
    for (int k = 0; k < n; ++k)
      L(k, l) = gamma_(k, l) == 0.0 ? 0.0 : gamma_(k, l) * (xp[pow_a_(k, l)] + coef_b_(k, l) * xp[pow_b_(k, l)]);
  return L;
}

double InflowModel::induced(const Eigen::VectorXd& x, double rb, double psi, const RotorFlow& flow) const {
  check_state(x, size(), "inflow state");
  check_position(rb, psi);
  switch (spec_.kind) {
    case InflowKind::Prescribed: return spec_.lambda_i;
    case InflowKind::Uniform:
    case InflowKind::VortexWake: return x(0);
    case InflowKind::Linear: {
      const FlowParameters p = flow_parameters(x, flow);
      const double kx = 4.0 / 3.0 * (p.X - 1.8 * flow.mu * p.VT), ky = -2.0 * flow.mu;
      return x(0) * (1.0 + kx * rb * std::cos(psi) + ky * rb * std::sin(psi));
    }
    case InflowKind::PittPeters: return x(0) + rb * (x(1) * std::sin(psi) + x(2) * std::cos(psi));
    case InflowKind::PetersHe: break;
  }
  const double c1 = std::cos(psi), s1 = std::sin(psi), rb2 = rb * rb;
  double cr = 1.0, sr = 0.0, rbr = 1.0;  // cos(r psi), sin(r psi), rb^r of the current harmonic
  int r = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    while (r < index_[k].r) {
      const double c = cr * c1 - sr * s1;
      sr = sr * c1 + cr * s1;
      cr = c;
      rbr *= rb;
      ++r;
    }
    const Shape& sh = shape_[k];
    double poly = 0.0;
    for (int i = sh.terms - 1; i >= 0; --i) poly = poly * rb2 + coef_[sh.begin + i];
    sum += x(static_cast<Eigen::Index>(k)) * rbr * poly * (index_[k].sine ? sr : cr);
  }
  return sum;
}

double InflowModel::mean_induced(const Eigen::VectorXd& x, const RotorFlow& flow) const {
  check_state(x, size(), "inflow state");
  (void)flow;  // the linear terms of Drees and Pitt-Peters average to zero over the disk
  switch (spec_.kind) {
    case InflowKind::Prescribed: return spec_.lambda_i;
    case InflowKind::PetersHe: {
      double m = 0.0;
      for (std::size_t k = 0; k < index_.size() && index_[k].r == 0; ++k)
        m += x(static_cast<Eigen::Index>(k)) * shape_[k].disk_mean;
      return m;
    }
    default: return x(0);
  }
}

void InflowModel::add_load(double rb, double psi, double dCT, Eigen::VectorXd& tau) const {
  check_state(tau, size(), "inflow forcing");
  check_position(rb, psi);
  switch (spec_.kind) {
    case InflowKind::Prescribed: return;
    case InflowKind::Uniform:
    case InflowKind::Linear:
    case InflowKind::VortexWake: tau(0) += dCT; return;
    case InflowKind::PittPeters:
      tau(0) += dCT;
      tau(1) += dCT * rb * std::sin(psi);
      tau(2) += dCT * rb * std::cos(psi);
      return;
    case InflowKind::PetersHe: break;
  }
  const double c1 = std::cos(psi), s1 = std::sin(psi), rb2 = rb * rb;
  double cr = 1.0, sr = 0.0, rbr = 1.0;
  int r = 0;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    while (r < index_[k].r) {
      const double c = cr * c1 - sr * s1;
      sr = sr * c1 + cr * s1;
      cr = c;
      rbr *= rb;
      ++r;
    }
    const Shape& sh = shape_[k];
    double poly = 0.0;
    for (int i = sh.terms - 1; i >= 0; --i) poly = poly * rb2 + coef_[sh.begin + i];
    // tau/2 of the published forcing: (1/2)(1/(2 pi)) pi dCT phi for r = 0, (1/2)(1/pi) pi dCT phi trig.
    const double w = r == 0 ? 0.25 : 0.5 * (index_[k].sine ? sr : cr);
    tau(static_cast<Eigen::Index>(k)) += w * dCT * rbr * poly;
  }
}

Eigen::VectorXd InflowModel::residual(const Eigen::VectorXd& x, const Eigen::VectorXd& dx_dpsi, const Eigen::VectorXd& tau,
                                      const RotorFlow& flow) const {
  const int n = size();
  check_state(x, n, "inflow state");
  check_state(dx_dpsi, n, "inflow state rate");
  check_state(tau, n, "inflow forcing");
  if (n == 0) return {};
  const FlowParameters p = flow_parameters(x, flow);
  if (!dynamic()) return Eigen::VectorXd::Constant(1, 2.0 * p.VT * x(0) - tau(0));
  Eigen::VectorXd g = gain(p.X).partialPivLu().solve(x);
  g(0) *= p.VT;
  g.tail(n - 1) *= p.V;
  return mass_ * dx_dpsi + g - tau;
}

Eigen::VectorXd InflowModel::initial_state(double ct, const RotorFlow& flow) const {
  const int n = size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (n == 0) return x;
  const double l0 = momentum_lambda0(ct, flow);
  x(0) = spec_.kind == InflowKind::PetersHe ? l0 / kSqrt3 : l0;
  return x;
}

}  // namespace cbm::aero
