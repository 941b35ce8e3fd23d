#pragma once
// The flight conditions of the aeroelastic analyses (FORMATS.md section 7: blocks `hover` and
// `flight`, with the trim): what is held and what is trimmed.
#include <optional>
#include <vector>

namespace cbm::dyn {

/// `hover`: a collective sweep or thrust targets (the collective then trimmed).
struct HoverSpec {
  std::vector<double> collective_deg;  // [deg]
  std::vector<double> ct;              // thrust coefficient targets [-]
};

enum class TrimType { None, WindTunnel, Moments, Propulsive };
/// The name used in files and messages: "none", "wind_tunnel", "moments", "propulsive".
const char* to_string(TrimType t);

struct TrimSpec {
  TrimType type = TrimType::None;
  double ct = 0.0;            // WindTunnel, Moments: thrust coefficient target [-]
  double roll_Nm = 0.0;       // Moments: hub roll moment target, fixed frame Mx [N m]
  double pitch_Nm = 0.0;      // Moments: hub pitch moment target, fixed frame My [N m]
  double weight_N = 0.0;      // Propulsive: vehicle weight [N]
  double drag_area_m2 = 0.0;  // Propulsive: fuselage equivalent flat-plate area [m^2]
  // None: the prescribed controls; the others: the starting point of the trim iterations.
  double theta0_deg = 0.0, theta1c_deg = 0.0, theta1s_deg = 0.0;  // [deg]
  bool controls_given = false;                                    // controls written in the file (else the solver estimates them)
};

/// `flight`: one condition.
struct FlightSpec {
  std::optional<double> mu;     // advance ratio V cos(alpha_s) / (Omega R) [-]
  std::optional<double> speed;  // or the flight speed V [m/s]
  double shaft_deg = 0.0;       // alpha_s, positive nose up (aft tilt) [deg]
  TrimSpec trim;
};

}  // namespace cbm::dyn
