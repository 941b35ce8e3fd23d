// Dissimilar blades of a rotor (cbm/dyn/rotor_model.hpp).
#include "cbm/dyn/rotor_model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cbm/error.hpp"

namespace cbm::dyn {
namespace {

// A pitch offset beyond this is not a tab or pitch-link setting but another collective [deg].
constexpr double kMaxPitchOffsetDeg = 10.0;

}  // namespace

void validate_differences(const RotorModel& rotor, const std::string& source) {
  std::vector<bool> seen(static_cast<std::size_t>(std::max(rotor.blades, 0)), false);
  for (std::size_t i = 0; i < rotor.differences.size(); ++i) {
    const BladeDifference& d = rotor.differences[i];
    const std::string item = fmt::format("blade_differences[{}]", i);
    if (d.blade < 1 || d.blade > rotor.blades)
      throw InputError(source, item + ".blade", fmt::format("{}: blades are numbered 1 to {}", d.blade, rotor.blades));
    if (seen[static_cast<std::size_t>(d.blade - 1)])
      throw InputError(source, item + ".blade", fmt::format("blade {} is listed twice", d.blade));
    seen[static_cast<std::size_t>(d.blade - 1)] = true;
    if (!(std::isfinite(d.mass_scale) && d.mass_scale > 0.0))
      throw InputError(source, item + ".mass_scale", fmt::format("{}: must be a finite value > 0", d.mass_scale));
    if (!(std::isfinite(d.stiffness_scale) && d.stiffness_scale > 0.0))
      throw InputError(source, item + ".stiffness_scale", fmt::format("{}: must be a finite value > 0", d.stiffness_scale));
    if (!(std::isfinite(d.pitch_offset_deg) && std::abs(d.pitch_offset_deg) <= kMaxPitchOffsetDeg))
      throw InputError(source, item + ".pitch_offset_deg",
                       fmt::format("{} deg: must be finite and within +-{} deg (a tab or pitch-link setting)", d.pitch_offset_deg,
                                   kMaxPitchOffsetDeg));
  }
}

BladeDifference difference_of(const RotorModel& rotor, int k) {
  for (const BladeDifference& d : rotor.differences)
    if (d.blade == k + 1) return d;
  BladeDifference nominal;
  nominal.blade = k + 1;
  return nominal;
}

BladeModel scaled(BladeModel b, double mass_scale, double stiffness_scale) {
  if (mass_scale == 1.0 && stiffness_scale == 1.0) return b;
  for (Station& s : b.stations) {
    s.mass *= mass_scale;
    s.stiffness *= stiffness_scale;
  }
  for (NonstructuralMass& n : b.nonstructural) {
    n.mass *= mass_scale;
    n.torsional_inertia *= mass_scale;
  }
  if (b.tip_mass) {
    b.tip_mass->mass *= mass_scale;
    b.tip_mass->inertia *= mass_scale;
  }
  return b;
}

BladeModel blade_of(const RotorModel& rotor, int k) {
  const BladeDifference d = difference_of(rotor, k);
  BladeModel b = rotor.blade;
  if (!d.stations.empty()) b.stations = d.stations;
  return scaled(std::move(b), d.mass_scale, d.stiffness_scale);
}

}  // namespace cbm::dyn
