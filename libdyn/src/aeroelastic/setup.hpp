#pragma once
// The parts of a rotor's aeroelastic model that do not change with the flight condition.
#include <memory>
#include <vector>

#include "blade_aero.hpp"
#include "airframe_coupling.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "wake_inflow.hpp"

namespace cbm::dyn::detail {

/// The blade with a pitch bearing to apply the controls at: the rotor's pitch link, or a rigid one.
BladeModel aero_blade(const BladeModel& b);

struct AeroSetup {
  AeroSetup(const RotorModel& rotor, const AeroelasticInputs& inputs, const AeroelasticOptions& options);

  const RotorAero* aero = nullptr;  // the rotor's aerodynamics (the caller keeps it alive)
  int blades = 1;
  double omega = 0.0;  // [rad/s]
  BladeModel blade;    // with its pitch bearing (the collective is built in per linearisation)
  /// Dissimilar blades (RotorModel::differences): every blade's model with its pitch bearing, and its
  /// pitch offset [rad]; empty: identical blades, `blade` stands for all.
  std::vector<BladeModel> dissimilar;
  std::vector<double> pitch_offsets;
  int solved_blades() const { return dissimilar.empty() ? 1 : blades; }
  const BladeModel& blade_model(int b) const { return dissimilar.empty() ? blade : dissimilar[static_cast<std::size_t>(b)]; }
  double pitch_offset(int b) const { return pitch_offsets.empty() ? 0.0 : pitch_offsets[static_cast<std::size_t>(b)]; }
  InflowModel inflow;
  /// inflow: vortex_wake: the wake and its frozen field (null for the other models); shared so that the
  /// const set-up's wake still moves between conditions.
  std::shared_ptr<WakeCoupling> wake;
  AeroEnvironment env;        // V and shaft per condition
  double thrust_scale = 1.0;  // rho pi R^2 (Omega R)^2 [N]
  double flap_span = 1.0;     // R - e [m]
  double gravity = 0.0;       // [m/s^2]
  ModalOptions modal_options;
  /// Coupled flights (AeroelasticOptions::coupled): the airframe without the blades; none when uncoupled.
  std::optional<CoupledAirframe> airframe;
  std::vector<std::string> warnings;  // legal but suspicious inputs, for FlightResult::warnings
};

}  // namespace cbm::dyn::detail
