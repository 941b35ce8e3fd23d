// Spanwise tables of the rotor's aerodynamic description (cbm/aero/rotor_aero.hpp).
#include "cbm/aero/rotor_aero.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace cbm::aero {

double SpanTable::at(double x) const {
  if (r.empty()) return 0.0;
  if (x <= r.front()) return values.front();
  if (x >= r.back()) return values.back();
  const auto hi = std::upper_bound(r.begin(), r.end(), x);
  const std::size_t k = static_cast<std::size_t>(hi - r.begin());
  const double t = (x - r[k - 1]) / (r[k] - r[k - 1]);
  return (1 - t) * values[k - 1] + t * values[k];
}

std::vector<DynamicStallTable> AeroSpec::stall_constants(const std::string& source) const {
  std::vector<DynamicStallTable> out;
  for (std::size_t k = 0; k < airfoils.models.size(); ++k) {
    const std::optional<DynamicStallTable> given = k < dynamic_stall.size() ? dynamic_stall[k] : std::nullopt;
    out.push_back(dynamic_stall_for(airfoils.models[k], given, fmt::format("{}: aero.airfoils[{}]", source, k)));
  }
  return out;
}

}  // namespace cbm::aero
