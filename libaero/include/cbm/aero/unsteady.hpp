#pragma once
// Unsteady 2-D airfoil aerodynamics of one blade section (FORMATS.md section 7 `aero.unsteady`,
// `dynamic_stall`; docs/unsteady_aero.md): quasi-steady (the static tables as they are), Theodorsen
// (attached-flow indicial lift and moment: Wagner's function as R.T. Jones's two exponentials,
// Prandtl-Glauert time scaling, apparent mass) and Leishman-Beddoes dynamic stall (Leishman & Beddoes,
// "A semi-empirical model for dynamic stall", J. American Helicopter Society 34(3), 1989: compressible
// indicial attached flow, Kirchhoff trailing-edge separation with the separation point taken from the
// static table, the lagged leading-edge pressure and its critical value CN1, vortex lift with its
// convection over the chord and shedding).
//
// Offers:
//   UnsteadyAirfoil(model, airfoils, r, constants, chord, speed_of_sound)
//     .initial(input) -> UnsteadyState        the steady state at an input (the static table)
//     .step(state, next, dt) -> coefficients  advance over dt [s], inputs linear in between; no allocation
//     .advance(state, next, dt)               the same without the coefficients (sub-steps)
//     .evaluate(state) -> coefficients
//   periodic_response(airfoil, inputs over one period, period) -> coefficients over the period
//   DynamicStallTable (constants by Mach), naca0012_dynamic_stall(), dynamic_stall_for(), validate(),
//   read_dynamic_stall() / read_dynamic_stall_file()
//
// Conventions (cbm/aero/airfoil.hpp): alpha [rad] nose up, on the whole circle; cl perpendicular and cd
// along the section's relative wind (the wind at the three-quarter chord, as the blade element takes
// it); cn normal to the chord (positive toward the upper side), cc along the chord (positive toward
// the leading edge), so that cl = cn cos(alpha) + cc sin(alpha), cd = cn sin(alpha) - cc cos(alpha);
// cm about the quarter chord, nose up. Time is counted in semichords travelled, s = 2 V t / c.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cbm/aero/airfoil.hpp"

namespace cbm {
class StrictYaml;
}

namespace cbm::aero {

enum class UnsteadyModel { QuasiSteady, Theodorsen, LeishmanBeddoes };

/// "quasi_steady", "theodorsen", "leishman_beddoes" (the names of FORMATS.md section 7).
std::string to_string(UnsteadyModel m);
/// The model named `name`; InputError(source, item, ...) listing the names otherwise.
UnsteadyModel parse_unsteady_model(const std::string& name, const std::string& source, const std::string& item);

/// One set of Leishman-Beddoes constants at one Mach number (names of Leishman & Beddoes 1989). The
/// attached-flow normal-force slope, the zero-lift angle and the zero-lift drag are not among them:
/// they come from the static table at the Mach number, so that the model and the table agree.
struct DynamicStallConstants {
  // Circulatory indicial function phi_C(s) = 1 - A1 exp(-b1 beta^2 s) - A2 exp(-b2 beta^2 s) [-].
  double A1 = 0.3, A2 = 0.7, b1 = 0.14, b2 = 0.53;
  // Lag of the circulatory pitch-rate moment, exp(-b5 beta^2 s) with weight A5 [-].
  double A5 = 1.0, b5 = 5.0;
  double Tp = 1.7;            // leading-edge pressure lag [semichords]
  double Tf = 3.0;            // trailing-edge separation-point lag [semichords]
  double Tv = 6.0;            // vortex-lift decay [semichords]
  double Tvl = 7.0;           // vortex travel from the leading to the trailing edge [semichords]
  double CN1 = 1.45;          // critical lagged normal force of leading-edge separation, positive stall [-]
  std::optional<double> CN2;  // the same for negative stall [-] (< 0); absent: -CN1 (symmetric section)
  // Centre of pressure of the separated flow: cm = [K0 + K1 (1 - f) + K2 sin(pi f^m)] cn [-].
  double K0 = 0.0, K1 = -0.135, K2 = 0.0, m = 2.0;
  double eta = 0.95;    // chord-force recovery factor [-]
  double x_cp = 0.2;    // vortex centre of pressure travel: c/4 + x_cp (1 - cos(pi tau / Tvl)) c [-]
  double St_sh = 0.19;  // Strouhal number of vortex shedding: new vortex after Tvl + 2 (1 - f) / St_sh [-]
  // L-B's exponential fit of the separation point, f = 0.7 at alpha1: part of a published set, checked
  // (alpha1 below the static table's stall angle), not used in the time step, which takes f from the
  // static table itself. [deg]
  std::optional<double> alpha1_deg, S1_deg, S2_deg;
};

/// Constants along Mach: rows[i] at mach[i], linear in Mach between rows, held outside.
struct DynamicStallTable {
  std::vector<double> mach;                 // strictly increasing [-]
  std::vector<DynamicStallConstants> rows;  // as many as mach
  std::string source;                       // where they came from (for messages and outputs)
  /// The constants at Mach number `mach` [-]: linear between rows, the end rows outside (an optional constant
  /// is interpolated when both rows give it, else taken from the nearer row). Throws cbm::InputError(source,
  /// "dynamic_stall") when there are no rows or not one Mach number per row.
  DynamicStallConstants at(double mach) const;
};

/// The built-in set for `builtin: naca0012`, M 0.3 ... 0.7 (held outside); every number's source is in
/// unsteady_constants.cpp.
DynamicStallTable naca0012_dynamic_stall();

/// The constants an airfoil model runs Leishman-Beddoes with: `given` when there is one; the cited set
/// for the built-in NACA 0012; for a linear airfoil (no stall: only the attached-flow constants act) the
/// M 0.3 row of that set. A C81 table without constants is an InputError naming the table (`airfoil`)
/// and the constants to give: stall constants belong to an airfoil, and no generic set would say where
/// a given table stalls.
DynamicStallTable dynamic_stall_for(const AirfoilModel& model, const std::optional<DynamicStallTable>& given,
                                    const std::string& airfoil);

/// Physical-range checks of a table: Mach finite, >= 0 and increasing, one row per Mach; every constant
/// finite; time constants and decay rates positive; 0 <= A1, A2 and A1 + A2 <= 1; CN1 > 0 > CN2;
/// 0 < eta <= 1; 0 <= x_cp <= 0.375 (the vortex stays on the chord); |K0|, |K1|, |K2| < 1. Throws
/// InputError(source, "<constant> at Mach <M>", problem).
void validate(const DynamicStallTable& table, const std::string& source);
/// The same, and each row's alpha1 at or below the static stall angle of `airfoil` at that row's Mach
/// (the first maximum of cl above the zero-lift angle, within one degree: tabulated polars have 1 deg
/// steps and L-B's fit peaks at alpha1 itself).
void validate(const DynamicStallTable& table, const AirfoilModel& airfoil, const std::string& source);
/// The same for the constants of a blade's airfoils, tables[k] for airfoils.models[k] (a table without
/// a source is named `source` and its entry).
void validate(const std::vector<DynamicStallTable>& tables, const AirfoilDistribution& airfoils, const std::string& source);

/// Reads `dynamic_stall` (node n at key path `path` of the file y names): either one set for every Mach
/// number, {A1: 0.3, ..., CN1: 1.45, ...}, or a list of Mach rows [{mach: 0.3, A1: ...}, {mach: 0.4, ...}]
/// that all give the same constants, Mach increasing. Required in each set: Tp, Tf, Tv, Tvl, CN1, K0,
/// K1, K2; the others default to the values of DynamicStallConstants (L-B's indicial constants and
/// the usual vortex constants). Unknown keys are warnings with the nearest key; errors name the file
/// and the key path. Ranges are checked as validate(table, source).
DynamicStallTable read_dynamic_stall(const YAML::Node& n, const StrictYaml& y, const std::string& path);
/// A constants file (`cbm airfoil --constants FILE.yaml`): the same set or list, at the top or under a
/// `dynamic_stall` key (as in a rotor file's airfoil entry).
DynamicStallTable read_dynamic_stall_file(const std::string& file, std::vector<std::string>* warnings);

/// What the section sees at one instant.
struct SectionInput {
  double alpha = 0.0;       // angle of attack at the three-quarter chord [rad]: the quasi-steady angle the blade element computes
  double pitch_rate = 0.0;  // q = alpha_dot c / V of the chord relative to the air [-]
  double speed = 0.0;       // V, relative speed in the section plane [m/s]
  double mach = 0.0;        // V / speed of sound [-]
};

/// The model's state at one instant (plain data; copy it to keep a point of a march).
struct UnsteadyState {
  SectionInput input;       // the input the state is at
  double alpha_rate = 0.0;  // d alpha / dt over the last step [rad/s]
  double q_rate = 0.0;      // d q / dt over the last step [1/s]
  // Attached flow.
  double x1 = 0.0, x2 = 0.0;  // circulatory deficiencies: effective angle = alpha - x1 - x2 [rad]
  double nc_alpha = 0.0;      // quarter-chord angle rate through the non-circulatory lag T_alpha [rad/s]
  double nc_q = 0.0;          // q rate through the lag T_q [1/s]
  double nc_qm = 0.0;         // q rate through the moment lag T_M [1/s]
  double kq = 0.0;            // circulatory pitch-rate moment deficiency K'''_q [-]
  // Trailing-edge separation (L-B).
  double cn_potential = 0.0;  // attached normal force C_N^P [-]
  double cn_lagged = 0.0;     // C_N' = C_N^P through the leading-edge pressure lag Tp [-]
  double f_prime = 1.0;       // separation point of the lagged pressure, f(alpha_f) [-]
  double f = 1.0;             // f'' = f' through the boundary-layer lag Tf [-]
  // Leading-edge vortex (L-B).
  double vortex_feed = 0.0;             // C_V = C_N^C (1 - ((1 + sqrt f'') / 2)^2) [-]
  double cn_vortex = 0.0;               // vortex lift C_N^v [-]
  double tau_v = 0.0;                   // vortex clock since leading-edge separation [semichords]; 0: no vortex
  bool leading_edge_separated = false;  // |C_N'| beyond CN1 / CN2 at this instant
  double sigma_f = 1.0, sigma_v = 1.0;  // Tf and Tv divisors for the next step (state of the flow) [-]
};

struct UnsteadyCoefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;  // lift, drag (relative wind of the input), quarter-chord moment [-]
  double cn = 0.0, cc = 0.0;            // normal and chord force [-]
  double f = 1.0;                       // trailing-edge separation point f'' (1 attached) [-]
  double alpha_effective = 0.0;         // circulatory effective angle [rad]
  double cn_vortex = 0.0;               // vortex part of cn [-]
};

/// One blade section's unsteady airfoil. Holds what it needs of the airfoils (copied), so it may
/// outlive them; step() and evaluate() allocate nothing and are safe to call from several threads on
/// different states. Copies are cheap (they share the immutable data).
class UnsteadyAirfoil {
 public:
  /// model; the blade's airfoils and the station r/R where this section is (static coefficients, and
  /// the constants, blended in r as the static airfoils are); constants[k] for airfoils.models[k]
  /// (LeishmanBeddoes only; see dynamic_stall_for); chord [m]; speed of sound [m/s] (the
  /// non-circulatory time constant c / a). Throws InputError for inconsistent sizes or values.
  UnsteadyAirfoil(UnsteadyModel model, const AirfoilDistribution& airfoils, double r,
                  const std::vector<DynamicStallTable>& constants, double chord, double speed_of_sound);
  /// One airfoil everywhere.
  UnsteadyAirfoil(UnsteadyModel model, const AirfoilModel& airfoil, const DynamicStallTable& constants, double chord,
                  double speed_of_sound);
  UnsteadyModel model() const;
  double chord() const;           // [m]
  double speed_of_sound() const;  // [m/s]

  /// The steady state at `in` (no motion history): its coefficients are the static table's at
  /// (alpha, mach) when the pitch rate is 0.
  UnsteadyState initial(const SectionInput& in) const;
  /// Advances `state` by dt [s] > 0 to the input `next`, the input varying linearly in between, and
  /// returns the coefficients there. Non-finite input or dt <= 0: NumericalError.
  UnsteadyCoefficients step(UnsteadyState& state, const SectionInput& next, double dt) const;
  /// step() without the coefficients at the end (the same state): for sub-steps nobody reads.
  void advance(UnsteadyState& state, const SectionInput& next, double dt) const;
  /// The coefficients of a state.
  UnsteadyCoefficients evaluate(const UnsteadyState& state) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;  // immutable after construction: copies share it
};

/// Settings of the periodic solution.
struct PeriodicSettings {
  int max_cycles = 50;      // cycles marched at most
  double tolerance = 1e-8;  // largest change of cn, cc, cm over a cycle from the cycle before [-]
};

struct PeriodicResponse {
  std::vector<UnsteadyCoefficients> coefficients;  // at the input samples, in their order
  UnsteadyState state;                             // the state at the first sample after the last cycle
  int cycles = 0;                                  // cycles marched
  bool converged = false;                          // the last cycle repeated the one before within the tolerance
  double change = 0.0;                             // that largest change [-]
};

/// The periodic solution for a periodic input given at N uniform samples over one period [s]
/// (sample i at t = i period / N, the first repeating after the last): marches from the steady state at
/// the first sample, one period after another, until the coefficients repeat.
PeriodicResponse periodic_response(const UnsteadyAirfoil& airfoil, const std::vector<SectionInput>& over_one_period,
                                   double period_s, const PeriodicSettings& settings);
/// The same with the settings as arguments; `cycles_used` (may be null) receives the cycles marched.
/// Not converged within max_cycles: NumericalError naming the change reached.
std::vector<UnsteadyCoefficients> periodic_response(const UnsteadyAirfoil& airfoil,
                                                    const std::vector<SectionInput>& over_one_period, double period_s,
                                                    int max_cycles, double tolerance, int* cycles_used);

}  // namespace cbm::aero
