#include "airframe_coupling.hpp"

#include <algorithm>
#include <numbers>

#include <fmt/format.h>

#include "../inertia.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn::detail {

double beam_mass(const BeamSystem& sys) {
  double m = 0.0;
  for (const QuadraturePoint& p : sys.mass_points) m += p.weight * section_inertia(p.section, p.frame).m;
  if (sys.tip) m += sys.tip->m;
  for (const LumpedInertia& l : sys.lumped) m += l.inertia.m;
  return m;
}

CoupledAirframe coupled_airframe(const std::string& rotor, const AeroelasticInputs& in, double blades_mass_kg, bool aerodynamics,
                                 std::vector<std::string>* warnings) {
  if (!in.airframe)
    throw InputError(rotor, "airframe", "a coupled flight needs the rotor file's `airframe:` (FORMATS.md section 12)");
  CoupledAirframe out;
  out.blades_mass_kg = blades_mass_kg;
  AirframeModel m = *in.airframe;
  if (m.rotor_mass_kg < blades_mass_kg && warnings)
    warnings->push_back(
        fmt::format("{}: rotor_mass_kg {:.1f} kg is below the blades' {:.1f} kg: the modes lose all of it, "
                    "and the coupled airframe is heavier at the hub than the file's",
                    m.source, m.rotor_mass_kg, blades_mass_kg));
  m.rotor_mass_kg = std::min(m.rotor_mass_kg, blades_mass_kg);
  const AirframeModes modes = airframe_without_rotor(m);
  AirframeCoupling& c = out.coupling;
  c.omega = 2.0 * std::numbers::pi * modes.freq_hz;
  c.zeta = modes.damping;
  // Hub-frame shapes: hub_to_airframe turns hub-frame vectors into the airframe frame.
  const Eigen::Matrix3d Tt = m.hub_to_airframe.transpose();
  c.hub.resize(6, modes.hub_shapes.cols());
  c.hub.topRows<3>() = Tt * modes.hub_shapes.topRows<3>();
  c.hub.bottomRows<3>() = Tt * modes.hub_shapes.bottomRows<3>();
  if (in.aero.clockwise)
    for (const int r : {1, 3, 5}) c.hub.row(r) *= -1.0;  // the mirror image: y, and the rotations about x and z
  c.aerodynamics = aerodynamics;
  out.model = std::make_shared<const AirframeModel>(std::move(m));
  return out;
}

VibrationResult coupled_vibration(const CoupledAirframe& a, const FlightResult& f, bool dissimilar) {
  HubLoads loads;
  loads.source = f.rotor + " (coupled flight)";
  loads.rpm = f.rpm;
  const int step = dissimilar ? 1 : f.blades;
  for (std::size_t n = static_cast<std::size_t>(step); n < f.hub_fixed.c[0].cos.size(); n += static_cast<std::size_t>(step)) {
    HubLoadHarmonic h;
    h.harmonic = static_cast<int>(n);
    for (int k = 0; k < 6; ++k) {
      h.cos(k) = f.hub_fixed.c[static_cast<std::size_t>(k)].cos[n];
      h.sin(k) = f.hub_fixed.c[static_cast<std::size_t>(k)].sin[n];
    }
    loads.harmonics.push_back(h);
  }
  return airframe_response(*a.model, loads);
}

}  // namespace cbm::dyn::detail
