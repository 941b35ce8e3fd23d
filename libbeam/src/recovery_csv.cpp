// Recovered fields as CSV (cbm/beam/recovery_csv.hpp).
#include "cbm/beam/recovery_csv.hpp"

#include <fstream>

#include <fmt/format.h>

#include "cbm/error.hpp"
#include "cbm/output_file.hpp"

namespace cbm::beam {

void write_recovery_csv(const RecoveredFields& f, std::ostream& out) {
  static const char* comp[6] = {"11", "22", "33", "23", "13", "12"};
  out << "element,x2,x3";
  for (const char* frame : {"beam", "material"}) {
    for (const char* c : comp) out << ",strain" << c << "_" << frame;
    for (const char* c : comp) out << ",stress" << c << "_" << frame;
  }
  out << '\n';
  for (const PointField& p : f.gauss) {
    out << p.element + 1 << fmt::format(",{:.9e},{:.9e}", p.x(0), p.x(1));
    for (const Vector6d* v : {&p.strain_beam, &p.stress_beam, &p.strain_material, &p.stress_material})
      for (int i = 0; i < 6; ++i) out << fmt::format(",{:.9e}", (*v)(i));
    out << '\n';
  }
}

void write_recovery_csv(const RecoveredFields& fields, const std::string& path) {
  std::ofstream out = open_output(path);
  write_recovery_csv(fields, out);
  close_output(out, path);
}

}  // namespace cbm::beam
