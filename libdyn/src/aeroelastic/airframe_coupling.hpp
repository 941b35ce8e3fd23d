#pragma once
// Rotor-fuselage coupling (`cbm flight --coupled`, FORMATS.md section 12): the airframe file's modes
// as the periodic solution sees them, and the airframe's response for vibration.json.
//
// The file's modes hold the whole rotor's mass at the hub (rotor_mass_kg). The coupled solution models
// the blades, so their mass is taken out of the modes (NASA TM 102794 appendix A, as `cbm vibration`
// does with the whole rotor mass) and the blades' inertia comes back through their root loads; what
// the rotor mass holds beyond the blades (hub, swashplate) stays in the modes. A file whose rotor
// mass is below the blades' loses all of it (a warning says so).
#include <memory>
#include <string>
#include <vector>

#include "cbm/dyn/aeroelastic.hpp"
#include "periodic.hpp"

namespace cbm::dyn::detail {

struct CoupledAirframe {
  AirframeCoupling coupling;                   // mass-normalised modes, shapes in the model's hub frame
  std::shared_ptr<const AirframeModel> model;  // the file's model with rotor_mass_kg = the mass removed
  double blades_mass_kg = 0.0;                 // all blades [kg]
};

/// Total mass of a beam model: mass points, tip body and lumped masses [kg].
double beam_mass(const BeamSystem& sys);

/// The airframe of `in` for a rotor whose blades weigh `blades_mass_kg` in all; clockwise rotors are
/// solved as their mirror image, so the shapes are mirrored (y, rx, rz). Throws InputError naming the
/// rotor when there is no airframe; `warnings` gets the rotor-mass note.
CoupledAirframe coupled_airframe(const std::string& rotor, const AeroelasticInputs& in, double blades_mass_kg, bool aerodynamics,
                                 std::vector<std::string>* warnings = nullptr);

/// vibration.json of a coupled flight: the airframe without the blades under the flight's hub loads
/// (which carry the blades' inertia on the moving hub), harmonics >= 1 of hub_fixed that the blades
/// carry (multiples of N, or all with dissimilar blades).
VibrationResult coupled_vibration(const CoupledAirframe& a, const FlightResult& flight, bool dissimilar);

}  // namespace cbm::dyn::detail
