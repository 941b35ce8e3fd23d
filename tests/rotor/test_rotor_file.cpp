// Rotor-file strictness (FORMATS.md section 6; issue 9 items 7, 11, 13): unknown keys warned at every
// level with the nearest known key, non-finite numbers and non-integer counts refused, a key given
// twice refused (YAML 1.2: keys of a mapping are unique), the blocks of the aeroelastic analysis
// known, and a blade axis that does not end at `radius` refused naming both numbers.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "blades.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "read_rotor_model.hpp"
#include "cbm/error.hpp"

namespace cbm::rotor {
namespace {

using namespace cbm::dyn;
using test::read_rotor_model;

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / ("cbm_test_rotor_file_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

const std::string kStations =
    "  stations:\n"
    "    - {r: 0, stiffness: [[1e9,0,0,0,0,0],[0,1e8,0,0,0,0],[0,0,1e8,0,0,0],[0,0,0,1e5,0,0],[0,0,0,0,1e5,0],"
    "[0,0,0,0,0,1e6]], mass: [[10,0,0,0,0,0],[0,10,0,0,0,0],[0,0,10,0,0,0],[0,0,0,0.1,0,0],[0,0,0,0,0.01,0],"
    "[0,0,0,0,0,0.09]]}\n"
    "    - {r: 1, stiffness: [[1e9,0,0,0,0,0],[0,1e8,0,0,0,0],[0,0,1e8,0,0,0],[0,0,0,1e5,0,0],[0,0,0,0,1e5,0],"
    "[0,0,0,0,0,1e6]], mass: [[10,0,0,0,0,0],[0,10,0,0,0,0],[0,0,10,0,0,0],[0,0,0,0.1,0,0],[0,0,0,0,0.01,0],"
    "[0,0,0,0,0,0.09]]}\n";

// A complete rotor file using every key of section 6.
std::string rotor(const std::string& root =
                      "root:\n  type: articulated\n  articulated: {flap_hinge: 0.5, lag_hinge: 0.5, "
                      "flap_spring: 0, lag_spring: 0, pitch_link_stiffness: 8e4, lag_damper: 10}\n") {
  return "name: strict\nblades: 4\nradius: 10.0\nhub_radius: 0.5\nprecone: 0.0\nblade:\n" + kStations + root +
         "tip_mass: {mass: 1.0, offset: [0.0, 0.0], inertia: [0.0, 0.0, 0.0]}\nspeed: {rpm: 300}\n"
         "fanplot: {from: 0.2, to: 1.2, steps: 11, modes: 6}\n";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::vector<std::string> warnings_of(const std::string& text) { return read_rotor_model(write("w.yaml", text)).warnings; }

std::string error_of(const std::string& text) {
  const fs::path p = write("e.yaml", text);
  try {
    read_rotor_model(p);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  return "";
}

TEST(RotorFileStrict, CompleteFileIsSilent) { EXPECT_TRUE(warnings_of(rotor()).empty()); }

TEST(RotorFileStrict, ShippedExamplesAreSilent) {
  for (const char* f : {"articulated_uniform.yaml", "uniform_tip_mass.yaml"}) {
    const RotorModel r = read_rotor_model(fs::path(CBM_SOURCE_DIR) / "examples" / "rotors" / f);
    EXPECT_TRUE(r.warnings.empty()) << f << ": " << r.warnings.front();
  }
}

TEST(RotorFileStrict, MisspeltKeysAreWarnedAtEveryLevelWithTheNearestKey) {
  struct Case {
    std::string from, to, warning;
  };
  const Case cases[] = {
      {"precone: 0.0", "precone: 0.0\nprecon: 1.0", "unknown key 'precon' (line 6) (ignored; did you mean 'precone'?)"},
      {"blade:\n", "blade:\n  beamdyn_file: x.inp\n", "unknown key 'blade.beamdyn_file' (line 7) (ignored)"},
      {"{r: 0, stiffness", "{r: 0, twst: 3, stiffness", "unknown key 'blade.stations[0].twst'"},
      {"lag_damper: 10", "lag_dampr: 10",
       "unknown key 'root.articulated.lag_dampr' (line 12) (ignored; did you mean 'lag_damper'?)"},
      {"type: articulated", "type: articulated\n  hinge: 1", "unknown key 'root.hinge'"},
      {"offset: [0.0, 0.0]", "offst: [0.0, 0.0]", "unknown key 'tip_mass.offst'"},
      {"{rpm: 300}", "{rpm: 300, rmp: 250}", "unknown key 'speed.rmp'"},
      {"steps: 11", "steps: 11, step: 3", "unknown key 'fanplot.step'"},
  };
  for (const Case& c : cases) {
    const auto w = warnings_of(replaced(rotor(), c.from, c.to));
    ASSERT_EQ(w.size(), 1u) << c.to;
    EXPECT_NE(w[0].find(c.warning), std::string::npos) << w[0];
  }
  // The misspelt damper is not read: the model has none (the warning says why).
  const RotorModel r = read_rotor_model(write("damper.yaml", replaced(rotor(), "lag_damper: 10", "lag_dampr: 10")));
  EXPECT_EQ(r.blade.root.lag_damper, 0.0);
}

TEST(RotorFileStrict, BlocksOfTheAeroelasticAnalysisAreKnown) {
  // Read by the aeroelastic reader (FORMATS.md section 7), not warned about here.
  std::string t = rotor() +
                  "aero: {chord: {r: [0, 1], m: [0.5, 0.5]}, root_cutout: 0.2, airfoils: [{r: 0, builtin: linear}]}\n"
                  "air: {density: 1.225, speed_of_sound: 340.3}\ninflow: {model: uniform}\nhover: {collective_deg: {from: 0, to: "
                  "12, steps: 13}}\n"
                  "flight: {mu: 0.15, trim: {type: wind_tunnel, ct: 0.006}}\nrotation: counterclockwise\n"
                  "nonstructural_mass: [{r: [0.2, 0.5], kg_per_m: 1.0, x2: 0.01}, {r: 0.9, kg: 0.5}]\n";
  EXPECT_TRUE(warnings_of(t).empty()) << warnings_of(t).front();
}

TEST(RotorFileStrict, BladeDifferencesAreReadAndChecked) {
  // FORMATS.md section 7: per-blade scales and pitch offsets; the other blades nominal.
  const std::string list =
      "blade_differences:\n  - {blade: 2, mass_scale: 1.02, stiffness_scale: 0.97, pitch_offset_deg: 0.2}\n"
      "  - {blade: 4, mass_scale: 0.99}\n";
  EXPECT_TRUE(warnings_of(rotor() + list).empty());
  const RotorModel r = read_rotor_model(write("differences.yaml", rotor() + list));
  ASSERT_EQ(r.differences.size(), 2u);
  EXPECT_EQ(r.differences[0].blade, 2);
  EXPECT_DOUBLE_EQ(r.differences[0].mass_scale, 1.02);
  EXPECT_DOUBLE_EQ(r.differences[0].stiffness_scale, 0.97);
  EXPECT_DOUBLE_EQ(r.differences[0].pitch_offset_deg, 0.2);
  EXPECT_DOUBLE_EQ(r.differences[1].stiffness_scale, 1.0);
  // Blade 3 is nominal; blade 2's sections and tip mass carry its scales.
  EXPECT_DOUBLE_EQ(difference_of(r, 2).mass_scale, 1.0);
  const BladeModel b2 = blade_of(r, 1);
  EXPECT_DOUBLE_EQ(b2.stations[0].mass(0, 0), 1.02 * r.blade.stations[0].mass(0, 0));
  EXPECT_DOUBLE_EQ(b2.stations[0].stiffness(3, 3), 0.97 * r.blade.stations[0].stiffness(3, 3));
  EXPECT_DOUBLE_EQ(b2.tip_mass->mass, 1.02 * r.blade.tip_mass->mass);
  EXPECT_NE(error_of(rotor() + "blade_differences:\n  - {blade: 5}\n").find("blade_differences[0].blade"), std::string::npos);
  EXPECT_NE(error_of(rotor() + "blade_differences:\n  - {blade: 1}\n  - {blade: 1, mass_scale: 1.1}\n").find("listed twice"),
            std::string::npos);
  EXPECT_NE(error_of(rotor() + "blade_differences:\n  - {blade: 1, stiffness_scale: -1}\n").find("stiffness_scale"),
            std::string::npos);
  EXPECT_NE(error_of(rotor() + "blade_differences: {blade: 1}\n").find("expected a list"), std::string::npos);
  const auto w = warnings_of(rotor() + "blade_differences:\n  - {blade: 1, mass_scal: 1.1}\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("blade_differences[0].mass_scal"), std::string::npos) << w[0];
}

TEST(RotorFileStrict, MissingAirAndInflowAreSaid) {
  // Defaults that change the answer are used with a word, not silently (issue 20).
  const std::string aero = "aero: {chord: {r: [0, 1], m: [0.5, 0.5]}, airfoils: [{r: 0, builtin: linear}]}\n";
  const std::vector<std::string> w = warnings_of(rotor() + aero);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("air: not given: ISA sea level is used"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("inflow: not given: uniform momentum inflow is used"), std::string::npos) << w[1];
  const std::vector<std::string> w2 = warnings_of(rotor() + aero + "air: {density: 1.0}\ninflow: {model: uniform}\n");
  ASSERT_EQ(w2.size(), 1u);
  EXPECT_NE(w2[0].find("air: speed_of_sound not given"), std::string::npos) << w2[0];
  // Misspelt keys inside the aero blocks get the nearest known key, as everywhere in a rotor file.
  const std::vector<std::string> w3 =
      warnings_of(rotor() + aero + "air: {density: 1.0, speed_of_sound: 340}\ninflow: {model: uniform, harmonic: 4}\n");
  ASSERT_EQ(w3.size(), 1u);
  EXPECT_NE(w3[0].find("inflow.harmonic"), std::string::npos) << w3[0];
  EXPECT_NE(w3[0].find("harmonics"), std::string::npos) << w3[0];
}

TEST(RotorFileStrict, JointValuesOfAClampedRootAreWarned) {
  const auto w = warnings_of(rotor("root: {type: clamped, flap_hinge: 0.5}\n"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("root.flap_hinge: ignored for a clamped root"), std::string::npos) << w[0];
}

TEST(RotorFileStrict, NonFiniteNumbersAreRefused) {
  EXPECT_NE(error_of(replaced(rotor(), "flap_spring: 0", "flap_spring: .nan"))
                .find("root.articulated.flap_spring: '.nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "{mass: 1.0", "{mass: .inf")).find("tip_mass.mass: '.inf' is not a finite number"),
            std::string::npos);
  EXPECT_NE(
      error_of(replaced(rotor(), "[0,0,0,0,0,1e6]], mass", "[0,0,0,0,0,.NaN]], mass")).find("blade.stations[0].stiffness[5][5]"),
      std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "lag_damper: 10", "lag_damper:"))
                .find("root.articulated.lag_damper: expected a number, found nothing"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "radius: 10.0", "radius: 1e999")).find("radius"), std::string::npos);
}

TEST(RotorFileStrict, CountsMustBeWholeNumbers) {
  EXPECT_NE(error_of(replaced(rotor(), "blades: 4", "blades: 4.5")).find("blades: 4.5 is not a whole number"), std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "steps: 11", "steps: 2.5")).find("fanplot.steps: 2.5 is not a whole number"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "modes: 6", "modes: 0")).find("fanplot.modes: 0 is outside [1"), std::string::npos);
  EXPECT_NE(error_of(replaced(rotor(), "blades: 4", "blades: 0")).find("blades: 0 is outside"), std::string::npos);
}

TEST(RotorFileStrict, KeysGivenTwiceAreRefused) {
  const std::string msg = error_of(replaced(rotor(), "hub_radius: 0.5", "hub_radius: 0.5\nradius: 9.0"));
  EXPECT_NE(msg.find("line 5: key 'radius' given twice in one mapping (first on line 3)"), std::string::npos) << msg;
  EXPECT_NE(error_of(replaced(rotor(), "lag_damper: 10", "lag_damper: 10, flap_spring: 5")).find("key 'flap_spring' given twice"),
            std::string::npos);
}

TEST(RotorFileStrict, ReferenceAxisMustRunFromTheRootToRadius) {
  // A straight axis from the root (0.5 m) to 5 m in a rotor of radius 10 m would be stretched.
  const std::string axis = "  reference_axis: {x: [0.5, 5.0], y: [0, 0], z: [0, 0]}\n";
  std::string msg = error_of(replaced(rotor(), "blade:\n", "blade:\n" + axis));
  EXPECT_NE(msg.find("radius: 10 m, but blade.reference_axis ends 5 m from the rotation axis; set radius: 5"), std::string::npos)
      << msg;
  msg = error_of(replaced(rotor(), "blade:\n", "blade:\n  reference_axis: {x: [1.0, 10.0], y: [0, 0], z: [0, 0]}\n"));
  EXPECT_NE(msg.find("blade.reference_axis point 0: (1, 0, 0) m is not the blade root: hub_radius is 0.5 m"), std::string::npos)
      << msg;
  // A swept tip ends at the distance sqrt(x^2 + y^2) = radius.
  const std::string swept = "  reference_axis: {x: [0.5, 8.0, 9.6], y: [0, 0, -2.8], z: [0, 0, 0]}\n";
  EXPECT_EQ(error_of(replaced(rotor(), "blade:\n", "blade:\n" + swept)), "");
}

}  // namespace
}  // namespace cbm::rotor

namespace cbm::rotor {
namespace {

// `gravity` (FORMATS.md section 7): [m/s^2], absent or 0 for none; negative or non-finite refused;
// a value that is not Earth's is warned (units); without an aero block it is warned as unused.
TEST(RotorFileGravity, IsReadCheckedAndWarned) {
  const std::string aero =
      "aero:\n  chord: {r: [0, 1], m: [0.3, 0.3]}\n  airfoils:\n    - {r: 0.0, builtin: naca0012}\n"
      "air: {density: 1.225, speed_of_sound: 340.3}\ninflow: {model: uniform}\n";
  const fs::path d = fs::temp_directory_path() / ("cbm_test_gravity_" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(d / name) << text;
    return d / name;
  };
  const std::string base = "name: g\nblades: 2\nradius: 10.0\nroot: {type: clamped}\nspeed: {rpm: 300}\nblade:\n" + kStations;
  const RotorFile ok = read_rotor_file(file("ok.yaml", base + aero + "gravity: 9.80665\n"));
  ASSERT_TRUE(ok.aeroelastic);
  EXPECT_EQ(ok.aeroelastic->gravity, 9.80665);
  EXPECT_TRUE(ok.rotor.warnings.empty());
  EXPECT_EQ(read_rotor_file(file("none.yaml", base + aero)).aeroelastic->gravity, 0.0);
  const RotorFile cm = read_rotor_file(file("cm.yaml", base + aero + "gravity: 980.665\n"));
  ASSERT_EQ(cm.rotor.warnings.size(), 1u);
  EXPECT_NE(cm.rotor.warnings[0].find("gravity: 980.665 m/s^2 is not Earth's"), std::string::npos) << cm.rotor.warnings[0];
  const RotorFile alone = read_rotor_file(file("alone.yaml", base + "gravity: 9.81\n"));
  EXPECT_FALSE(alone.aeroelastic);
  ASSERT_EQ(alone.rotor.warnings.size(), 1u);
  EXPECT_NE(alone.rotor.warnings[0].find("only hover, flight and manoeuvres take the weight"), std::string::npos);
  for (const char* bad : {"gravity: -9.81\n", "gravity: .nan\n", "gravity: heavy\n"}) {
    const fs::path p = file("bad.yaml", base + aero + bad);
    try {
      read_rotor_file(p);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p.string() + ": gravity"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace cbm::rotor
