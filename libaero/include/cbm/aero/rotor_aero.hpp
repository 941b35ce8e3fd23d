#pragma once
// The aerodynamic description of a rotor (FORMATS.md section 7: blocks `aero`, `air`, `inflow`,
// `rotation`) as plain values. Read with the rest of the rotor file by the rotor layer.
#include <optional>
#include <string>
#include <vector>

#include "cbm/aero/airfoil.hpp"
#include "cbm/aero/inflow.hpp"
#include "cbm/aero/unsteady.hpp"
#include "cbm/aero/vortex_wake.hpp"

namespace cbm::aero {

/// A spanwise distribution given at r/R points, linear between them, held outside.
struct SpanTable {
  std::vector<double> r;       // r/R, strictly increasing [-]
  std::vector<double> values;  // same length
  /// The value at r/R [-]: linear between the points, the end values outside; 0 for an empty table.
  double at(double r) const;
  /// True when the table has no points (not given).
  bool empty() const { return r.empty(); }
};

enum class TipLoss { None, Prandtl };

/// Lifting-line description of the blade (`aero` block).
struct AeroSpec {
  SpanTable chord_m;    // chord [m]
  SpanTable twist_deg;  // aerodynamic twist added to the collective [deg]
  /// x/c of the beam reference axis (the pitch axis) along the chord, from the leading edge [-]; the
  /// aerodynamic centre is at the quarter chord and the angle of attack is taken at the three-quarter
  /// chord. Default 0.25 (reference axis at the aerodynamic centre); from a SONATA blade, its pitch_axis.
  SpanTable pitch_axis;
  double root_cutout = 0.0;  // r/R where the lifting surface begins [-]
  AirfoilDistribution airfoils;
  TipLoss tip_loss = TipLoss::None;
  bool compressibility = true;  // Prandtl-Glauert on the built-in models (tables carry their own Mach)
  /// Unsteady airfoil aerodynamics of the sections (`aero.unsteady`; cbm/aero/unsteady.hpp).
  UnsteadyModel unsteady = UnsteadyModel::QuasiSteady;
  /// Per airfoil entry (airfoils.models[k]) its dynamic-stall constants when the file gives them
  /// (`dynamic_stall:`); dynamic_stall_for supplies the rest (the built-in NACA 0012's cited set).
  std::vector<std::optional<DynamicStallTable>> dynamic_stall;
  /// The constants each airfoil runs Leishman-Beddoes with (dynamic_stall_for of each entry; an
  /// InputError for a C81 table without constants). `source` names the file in messages.
  std::vector<DynamicStallTable> stall_constants(const std::string& source) const;
};

struct AirSpec {
  double density = 1.225;         // [kg/m^3]
  double speed_of_sound = 340.3;  // [m/s]
};

/// The aerodynamic description of a rotor (FORMATS.md section 7 blocks `aero`, `air`, `inflow`,
/// `rotation`): what the blade element and the inflow models need, nothing structural.
struct RotorAero {
  AeroSpec lifting_line;  // the `aero` block: chord, twist, pitch axis, airfoils, tip loss
  AirSpec air;
  InflowSpec inflow;
  /// The wake of `inflow: {model: vortex_wake, ...}` (inflow.kind VortexWake; ignored otherwise).
  WakeSpec wake;
  /// Clockwise rotor (`rotation: clockwise`): solved as its counterclockwise mirror image, lateral
  /// quantities mirrored on output.
  bool clockwise = false;
};

}  // namespace cbm::aero
