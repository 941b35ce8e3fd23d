// Bad input of the vortex wake (cbm/aero/vortex_wake.hpp, FORMATS.md section 7 `inflow: {model:
// vortex_wake, ...}`): one-line errors naming the key, never a crash; the memory check before allocating.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cbm/aero/vortex_wake.hpp"
#include "cbm/error.hpp"

namespace cbm::aero {
namespace {

struct Bad {
  const char* what;
  void (*edit)(WakeSpec&);
  const char* key;  // expected in the message
};

TEST(WakeInput, SpecErrorsNameTheKey) {
  const std::vector<Bad> table = {
      {"zero turns", [](WakeSpec& s) { s.turns = 0; }, "inflow.turns"},
      {"negative turns", [](WakeSpec& s) { s.turns = -2; }, "inflow.turns"},
      {"too many turns", [](WakeSpec& s) { s.turns = 1000; }, "inflow.turns"},
      {"zero step", [](WakeSpec& s) { s.azimuth_step_deg = 0.0; }, "inflow.azimuth_step_deg"},
      {"negative step", [](WakeSpec& s) { s.azimuth_step_deg = -10.0; }, "inflow.azimuth_step_deg"},
      {"step not dividing 90 deg", [](WakeSpec& s) { s.azimuth_step_deg = 7.0; }, "inflow.azimuth_step_deg"},
      {"step dividing 360 but not 90", [](WakeSpec& s) { s.azimuth_step_deg = 20.0; }, "inflow.azimuth_step_deg"},
      {"coarse step", [](WakeSpec& s) { s.azimuth_step_deg = 45.0; }, "inflow.azimuth_step_deg"},
      {"NaN step", [](WakeSpec& s) { s.azimuth_step_deg = std::nan(""); }, "inflow.azimuth_step_deg"},
      {"zero core", [](WakeSpec& s) { s.core_radius_chords = 0.0; }, "inflow.core_radius_chords"},
      {"negative core", [](WakeSpec& s) { s.core_radius_chords = -0.1; }, "inflow.core_radius_chords"},
      {"core larger than the chord", [](WakeSpec& s) { s.core_radius_chords = 1.5; }, "inflow.core_radius_chords"},
      {"near wake shorter than a step", [](WakeSpec& s) { s.near_wake_deg = 5.0; }, "inflow.near_wake_deg"},
      {"no inboard line", [](WakeSpec& s) { s.inboard_lines = 0; }, "inflow.inboard_lines"},
      {"negative continuation", [](WakeSpec& s) { s.far_wake_radii = -1.0; }, "inflow.far_wake_radii"},
      {"relaxation above 1", [](WakeSpec& s) { s.relaxation = 1.5; }, "inflow.relaxation"},
      {"negative core overlap", [](WakeSpec& s) { s.convection_core_segments = -0.1; }, "inflow.convection_core_segments"},
      {"zero tolerance", [](WakeSpec& s) { s.tolerance = 0.0; }, "inflow.tolerance"},
      {"no iteration", [](WakeSpec& s) { s.max_iterations = 0; }, "inflow.max_iterations"},
      {"negative prescribed CT", [](WakeSpec& s) { s.prescribed_ct = -0.01; }, "inflow.prescribed_ct"},
  };
  for (const Bad& b : table) {
    WakeSpec s;
    b.edit(s);
    try {
      validate(s, 0.064, 4, "rotor.yaml");
      ADD_FAILURE() << b.what << ": accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("rotor.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find(b.key), std::string::npos) << b.what << ": " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;  // one line
    }
  }
  WakeSpec ok;
  EXPECT_NO_THROW(validate(ok, 0.064, 4, "rotor.yaml"));
  ok.azimuth_step_deg = 7.5;  // divides 90
  EXPECT_NO_THROW(validate(ok, 0.064, 4, "rotor.yaml"));
}

TEST(WakeInput, MemoryCheckedBeforeAllocating) {
  WakeSpec s;
  s.turns = 100;
  s.azimuth_step_deg = 0.5;
  s.memory_limit_mb = 100.0;
  WakeRotor r;
  r.blades = 4;
  r.radius_m = 8.18;
  r.tip_chord_m = 0.527;
  r.tip_speed_m_s = 221.0;
  const VortexWake::Size size = VortexWake::size(s, 4, 1, 40, false);
  EXPECT_GT(size.bytes, 100e6);
  VortexWake wake(s, r, "rotor.yaml");
  LiftingLine ll;
  for (int i = 0; i < 40; ++i) ll.r.push_back(0.2 + 0.8 * (i + 0.5) / 40);
  ll.root = 0.2;
  ll.gamma = {Eigen::MatrixXd::Constant(36, 40, 0.01)};
  try {
    wake.update(ll, RotorFlow{0.2, 0.0});
    ADD_FAILURE() << "a wake of " << size.bytes / 1e6 << " MB allocated";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("memory_limit_mb"), std::string::npos) << m;
    EXPECT_NE(m.find("inflow.turns"), std::string::npos) << m;
  }
}

TEST(WakeInput, LiftingLineErrors) {
  WakeSpec s;
  s.free = false;
  WakeRotor r;
  r.blades = 2;
  r.radius_m = 1.0;
  r.tip_chord_m = 0.1;
  r.tip_speed_m_s = 200.0;
  auto line = [] {
    LiftingLine ll;
    ll.r = {0.3, 0.5, 0.7, 0.9};
    ll.root = 0.2;
    ll.gamma = {Eigen::MatrixXd::Constant(1, 4, 0.01)};
    return ll;
  };
  struct Case {
    const char* what;
    LiftingLine ll;
    RotorFlow flow;
  };
  std::vector<Case> cases;
  {
    LiftingLine ll = line();
    ll.r = {0.3, 0.25, 0.7, 0.9};
    cases.push_back({"stations not increasing", ll, {}});
  }
  {
    LiftingLine ll = line();
    ll.r.back() = 1.0;
    cases.push_back({"station at the tip", ll, {}});
  }
  {
    LiftingLine ll = line();
    ll.gamma[0](0, 1) = std::nan("");
    cases.push_back({"NaN circulation", ll, {}});
  }
  {
    LiftingLine ll = line();
    ll.gamma = {Eigen::MatrixXd::Constant(1, 3, 0.01)};
    cases.push_back({"circulation of 3 stations", ll, {}});
  }
  {
    LiftingLine ll = line();
    ll.gamma = {Eigen::MatrixXd::Constant(2, 4, 0.01)};
    cases.push_back({"two azimuths", ll, {}});
  }
  cases.push_back({"one azimuth in forward flight", line(), RotorFlow{0.2, 0.0}});
  {
    LiftingLine ll = line();
    ll.gamma.push_back(ll.gamma[0]), ll.gamma.push_back(ll.gamma[0]);
    cases.push_back({"three lines for two blades", ll, {}});
  }
  {
    LiftingLine ll = line();
    ll.position = {{Eigen::Matrix3Xd::Zero(3, 2)}};
    cases.push_back({"positions of two stations", ll, {}});
  }
  for (const Case& c : cases) {
    VortexWake wake(s, r, "rotor.yaml");
    try {
      wake.update(c.ll, c.flow);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("rotor.yaml"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  VortexWake wake(s, r, "rotor.yaml");
  EXPECT_NO_THROW(wake.update(line(), RotorFlow{}));
  EXPECT_THROW(VortexWake(WakeSpec{}, WakeRotor{.blades = 2, .radius_m = 0.0}), InputError);
}

}  // namespace
}  // namespace cbm::aero
