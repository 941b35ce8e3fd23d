#pragma once
// Sectional properties, the result of the sectional analysis. VABS ordering and conventions
// (DESIGN.md section 3): strains (eps11, 2eps12, 2eps13, kappa1, kappa2, kappa3), loads
// (F1, F2, F3, M1, M2, M3), all about the origin of the section frame unless stated otherwise.
#include <string>

#include "cbm/core/types.hpp"

namespace cbm::beam {

enum class ElementOrder { Linear, Quadratic, Mixed };

struct SectionProperties {
  std::string name;
  double area = 0.0;                              // [m^2]
  double mass_per_length = 0.0;                   // [kg/m]
  Matrix6d mass = Matrix6d::Zero();               // 6x6 mass matrix [kg/m, kg, kg m]
  Vector2d mass_center = Vector2d::Zero();        // [m]
  Vector2d centroid = Vector2d::Zero();           // geometric centroid [m]
  Matrix4d classical = Matrix4d::Zero();          // Euler-Bernoulli (F1, M1, M2, M3) [N, N m, N m^2]
  Matrix6d timoshenko = Matrix6d::Zero();         // generalised Timoshenko [N, N m, N m^2]
  Vector2d tension_center = Vector2d::Zero();     // [m]
  Vector2d shear_center = Vector2d::Zero();       // [m]
  double principal_inertia_angle_deg = 0.0;       // mass principal axes about the mass centre [deg]
  Vector2d principal_inertia = Vector2d::Zero();  // principal mass moments of inertia [kg m]
  double principal_bending_angle_deg = 0.0;       // principal bending axes about the tension centre [deg]
  int nodes = 0;
  int elements = 0;
  ElementOrder order = ElementOrder::Linear;
};

/// The name used in files and messages (FORMATS.md section 4): "linear", "quadratic", "mixed".
const char* to_string(ElementOrder o);

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
