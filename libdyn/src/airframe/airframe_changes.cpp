// Mode changes for sensitivity studies of the airframe response (NASA TM 102794 Table 8: the frequency
// and damping of chosen modes), on the file's modes or on the modes without the rotor.
#include <cmath>

#include <fmt/format.h>

#include "cbm/dyn/airframe.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn {
namespace {

/// Index of the change's mode (0-based) after checking the change itself.
Eigen::Index checked(const ModeChange& c, Eigen::Index modes, const std::string& source) {
  const std::string item = fmt::format("change of mode {}", c.mode);
  if (c.mode < 1 || c.mode > modes) throw InputError(source, item, fmt::format("no such mode (the airframe has {})", modes));
  if (!std::isfinite(c.freq_scale) || !(c.freq_scale > 0))
    throw InputError(source, item, fmt::format("frequency scale {:g} is not a positive factor", c.freq_scale));
  if (c.damping && !(*c.damping >= 0 && *c.damping < 1))
    throw InputError(source, item, fmt::format("damping {:g} is not a critical damping ratio in [0, 1)", *c.damping));
  return c.mode - 1;
}

}  // namespace

AirframeModel with_mode_changes(const AirframeModel& model, const std::vector<ModeChange>& changes) {
  AirframeModel m = model;
  for (const ModeChange& c : changes) {
    const Eigen::Index i = checked(c, m.modes(), m.source);
    m.freq_hz(i) *= c.freq_scale;
    if (c.damping) m.damping(i) = *c.damping;
  }
  validate_airframe(m);
  return m;
}

AirframeModes with_mode_changes(const AirframeModes& modes, const std::vector<ModeChange>& changes, const std::string& source) {
  AirframeModes out = modes;
  for (const ModeChange& c : changes) {
    const Eigen::Index k = checked(c, out.freq_hz.size(), source);
    // Column k continues file mode k + 1 (airframe_without_rotor orders them so).
    out.freq_hz(k) *= c.freq_scale;
    if (c.damping) out.damping(k) = *c.damping;
  }
  return out;
}

}  // namespace cbm::dyn
