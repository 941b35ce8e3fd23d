#include "aero_io.hpp"

#include "cbm/core/strict_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "cbm/error.hpp"

namespace cbm::rotor {

using namespace cbm::dyn;
using namespace cbm::aero;

namespace detail {
namespace {

namespace fs = std::filesystem;

// The rotor file's strict reader (cbm/core/strict_yaml.hpp) and the shapes the aero blocks add: a
// number or list, a flag, a word, a spanwise table. Unknown keys are the rotor schema's concern
// (declare_aero_keys), so they are warned with the nearest known key like every other rotor key.
struct Rd {
  const StrictYaml& y;

  [[noreturn]] void fail(const std::string& item, const std::string& problem) const { y.fail(item, problem); }
  void warn(const std::string& text) const { y.warn(text); }
  double number(const YAML::Node& n, const std::string& path) const { return y.number(n, path); }
  double number_or(const YAML::Node& parent, const char* key, const std::string& path, double def) const {
    return y.number_or(parent, key, path, def);
  }
  double required(const YAML::Node& parent, const char* key, const std::string& path) const {
    return y.required(parent, key, path);
  }
  std::vector<double> list(const YAML::Node& n, const std::string& path) const {
    if (!n) fail(path, "missing");
    if (n.IsScalar()) return {number(n, path)};
    if (!n.IsSequence()) fail(path, "expected a number or a list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], fmt::format("{}[{}]", path, i)));
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(path, fmt::format("'{}' is not true or false", n.Scalar()));
    }
  }
  std::string word(const YAML::Node& n, const std::string& path) const {
    if (!n || !n.IsScalar()) fail(path, "expected a name");
    return n.Scalar();
  }
  /// {r: [...], <key>: [...]} with r strictly increasing in [0, 1].
  SpanTable table(const YAML::Node& n, const std::string& path, const char* key) const {
    if (!n.IsMap()) fail(path, fmt::format("expected {{r: [...], {}: [...]}}", key));
    SpanTable t;
    t.r = list(n["r"], path + ".r");
    t.values = list(n[key], path + "." + key);
    if (t.r.size() != t.values.size()) fail(path, fmt::format("r has {} values, {} has {}", t.r.size(), key, t.values.size()));
    for (std::size_t i = 0; i < t.r.size(); ++i) {
      if (t.r[i] < 0.0 || t.r[i] > 1.0) fail(fmt::format("{}.r[{}]", path, i), "r/R outside [0, 1]");
      if (i > 0 && !(t.r[i] > t.r[i - 1])) fail(fmt::format("{}.r[{}]", path, i), "r not increasing");
    }
    return t;
  }

  AeroSpec aero(const YAML::Node& n, const fs::path& dir) const {
    AeroSpec a;
    if (!n.IsMap()) fail("aero", "expected a mapping");
    if (!n["chord"]) fail("aero.chord", "missing (chord distribution {r: [...], m: [...]})");
    a.chord_m = table(n["chord"], "aero.chord", "m");
    for (std::size_t i = 0; i < a.chord_m.values.size(); ++i)
      if (!(a.chord_m.values[i] > 0)) fail(fmt::format("aero.chord.m[{}]", i), "chord must be positive");
    if (n["twist"]) a.twist_deg = table(n["twist"], "aero.twist", "deg");
    if (const YAML::Node p = n["pitch_axis"]) {
      if (p.IsScalar()) {
        a.pitch_axis.r = {0.0};
        a.pitch_axis.values = {number(p, "aero.pitch_axis")};
      } else {
        a.pitch_axis = table(p, "aero.pitch_axis", "x_c");
      }
      for (double v : a.pitch_axis.values)
        if (v < -0.5 || v > 1.5) fail("aero.pitch_axis", fmt::format("x/c = {} is far off the chord", v));
    }
    a.root_cutout = number_or(n, "root_cutout", "aero", 0.0);
    if (a.root_cutout < 0.0 || a.root_cutout >= 1.0) fail("aero.root_cutout", "r/R must lie in [0, 1)");
    if (const YAML::Node t = n["tip_loss"]) {
      const std::string v = word(t, "aero.tip_loss");
      if (v == "prandtl")
        a.tip_loss = TipLoss::Prandtl;
      else if (v == "none")
        a.tip_loss = TipLoss::None;
      else
        fail("aero.tip_loss", fmt::format("unknown tip loss '{}' (prandtl or none)", v));
    }
    if (n["compressibility"]) a.compressibility = boolean(n["compressibility"], "aero.compressibility");
    if (n["unsteady"]) a.unsteady = parse_unsteady_model(word(n["unsteady"], "aero.unsteady"), y.file(), "aero.unsteady");
    const YAML::Node af = n["airfoils"];
    if (!af || !af.IsSequence() || af.size() == 0) fail("aero.airfoils", "missing (a list of {r, table | builtin})");
    for (std::size_t i = 0; i < af.size(); ++i) {
      const std::string p = fmt::format("aero.airfoils[{}]", i);
      const YAML::Node e = af[i];
      if (!e.IsMap()) fail(p, "expected {r: ..., table: FILE} or {r: ..., builtin: naca0012 | linear}");
      const double r = required(e, "r", p);
      if (r < 0.0 || r > 1.0) fail(p + ".r", "r/R outside [0, 1]");
      if (!a.airfoils.r.empty() && !(r > a.airfoils.r.back())) fail(p + ".r", "r not increasing");
      if ((e["table"] ? 1 : 0) + (e["builtin"] ? 1 : 0) != 1) fail(p, "give exactly one of table, builtin");
      AirfoilModel model;
      if (e["table"]) {
        const fs::path path = dir / word(e["table"], p + ".table");
        model = read_c81(path);
      } else {
        const std::string b = word(e["builtin"], p + ".builtin");
        if (b == "naca0012") {
          model = Naca0012Model{a.compressibility};
        } else if (b == "linear") {
          LinearModel l;
          l.lift_slope = number_or(e, "lift_slope", p, l.lift_slope);
          l.cd0 = number_or(e, "cd0", p, 0.0);
          l.compressibility = a.compressibility;
          if (!(l.lift_slope > 0)) fail(p + ".lift_slope", "must be positive");
          if (l.cd0 < 0) fail(p + ".cd0", "must not be negative");
          model = l;
        } else {
          fail(p + ".builtin", fmt::format("unknown built-in airfoil '{}' (naca0012 or linear)", b));
        }
      }
      a.airfoils.r.push_back(r);
      a.airfoils.models.push_back(std::move(model));
      a.dynamic_stall.push_back(
          e["dynamic_stall"] ? std::optional(read_dynamic_stall(e["dynamic_stall"], y, p + ".dynamic_stall")) : std::nullopt);
    }
    // Compressibility flag applies to built-in models declared before the flag was read too.
    for (auto& m : a.airfoils.models) {
      if (auto* l = std::get_if<LinearModel>(&m)) l->compressibility = a.compressibility;
      if (auto* c = std::get_if<Naca0012Model>(&m)) c->compressibility = a.compressibility;
    }
    if (a.unsteady == UnsteadyModel::LeishmanBeddoes) {
      // Every airfoil needs its constants (a C81 table without them is an error naming it), in range
      // and below the table's stall.
      validate(a.stall_constants(y.file()), a.airfoils, y.file());
    } else {
      for (std::size_t k = 0; k < a.dynamic_stall.size(); ++k)
        if (a.dynamic_stall[k])
          warn(fmt::format("aero.airfoils[{}].dynamic_stall: used by aero.unsteady: leishman_beddoes only (ignored)", k));
    }
    return a;
  }

  InflowSpec inflow(const YAML::Node& n) const {
    InflowSpec s;
    if (!n.IsMap()) fail("inflow", "expected {model: ...}");
    const std::string m = word(n["model"], "inflow.model");
    if (m == "prescribed")
      s.kind = InflowKind::Prescribed;
    else if (m == "uniform")
      s.kind = InflowKind::Uniform;
    else if (m == "linear" || m == "drees")
      s.kind = InflowKind::Linear;
    else if (m == "pitt_peters")
      s.kind = InflowKind::PittPeters;
    else if (m == "peters_he")
      s.kind = InflowKind::PetersHe;
    else if (m == "vortex_wake")
      s.kind = InflowKind::VortexWake;
    else
      fail("inflow.model",
           fmt::format("unknown inflow model '{}' (prescribed, uniform, linear, pitt_peters, peters_he, vortex_wake)", m));
    if (s.kind == InflowKind::Prescribed)
      s.lambda_i = required(n, "lambda_i", "inflow");
    else if (n["lambda_i"])
      warn("inflow.lambda_i is used by model prescribed only (ignored)");
    if (n["harmonics"]) {
      const double h = number(n["harmonics"], "inflow.harmonics");
      if (h < 0 || h != std::floor(h)) fail("inflow.harmonics", "must be a non-negative integer");
      s.harmonics = static_cast<int>(h);
      if (s.kind != InflowKind::PetersHe) warn("inflow.harmonics is used by model peters_he only (ignored)");
    }
    if (s.kind != InflowKind::VortexWake)
      for (const char* k : {"free", "turns", "azimuth_step_deg", "core_radius_chords"})
        if (n[k]) warn(fmt::format("inflow.{} is used by model vortex_wake only (ignored)", k));
    return s;
  }

  /// The wake keys of `inflow: {model: vortex_wake, free, turns, azimuth_step_deg, core_radius_chords}`
  /// (FORMATS.md section 7; absent keys take WakeSpec's defaults, FORMATS.md's example values). The
  /// ranges are the wake's own (aero::validate, which names the key): checked here with the rotor's
  /// blades and tip chord so that a bad file fails on reading, not in the middle of an analysis.
  WakeSpec wake(const YAML::Node& n, int blades, double tip_chord_over_radius) const {
    WakeSpec w;
    if (n["free"]) w.free = boolean(n["free"], "inflow.free");
    if (n["turns"]) {
      const double t = number(n["turns"], "inflow.turns");
      if (t != std::floor(t)) fail("inflow.turns", fmt::format("must be a whole number of revolutions, got {}", t));
      if (t < 1 || t > kMaxTurns) fail("inflow.turns", fmt::format("must be in 1 .. {}, got {}", kMaxTurns, t));
      w.turns = static_cast<int>(t);
    }
    w.azimuth_step_deg = number_or(n, "azimuth_step_deg", "inflow", w.azimuth_step_deg);
    w.core_radius_chords = number_or(n, "core_radius_chords", "inflow", w.core_radius_chords);
    validate(w, tip_chord_over_radius, blades, y.file());
    return w;
  }

  /// A number, a list, or {from, to, steps}.
  std::vector<double> sweep(const YAML::Node& n, const std::string& path) const {
    if (n.IsMap()) {
      const double a = required(n, "from", path), b = required(n, "to", path), s = required(n, "steps", path);
      if (s < 1 || s != std::floor(s)) fail(path + ".steps", "must be a positive integer");
      if (s > 1 && !(b > a)) fail(path, "need from < to");
      std::vector<double> v;
      for (int i = 0; i < static_cast<int>(s); ++i) v.push_back(s == 1 ? a : a + (b - a) * i / (s - 1));
      return v;
    }
    return list(n, path);
  }

  HoverSpec hover(const YAML::Node& n) const {
    HoverSpec h;
    if (!n.IsMap()) fail("hover", "expected {collective_deg: ...} or {ct: [...]}");
    if ((n["collective_deg"] ? 1 : 0) + (n["ct"] ? 1 : 0) != 1) fail("hover", "give exactly one of collective_deg, ct");
    if (n["collective_deg"]) h.collective_deg = sweep(n["collective_deg"], "hover.collective_deg");
    if (n["ct"]) {
      h.ct = sweep(n["ct"], "hover.ct");
      for (double c : h.ct)
        if (!(c > 0)) fail("hover.ct", "thrust coefficients must be positive");
    }
    return h;
  }

  TrimSpec trim(const YAML::Node& n) const {
    TrimSpec t;
    if (!n.IsMap()) fail("flight.trim", "expected {type: ...}");
    const std::string type = word(n["type"], "flight.trim.type");
    if (type == "none")
      t.type = TrimType::None;
    else if (type == "wind_tunnel")
      t.type = TrimType::WindTunnel;
    else if (type == "moments")
      t.type = TrimType::Moments;
    else if (type == "propulsive")
      t.type = TrimType::Propulsive;
    else
      fail("flight.trim.type", fmt::format("unknown trim type '{}' (none, wind_tunnel, moments, propulsive)", type));
    if (t.type == TrimType::WindTunnel || t.type == TrimType::Moments) {
      t.ct = required(n, "ct", "flight.trim");
      if (!(t.ct > 0)) fail("flight.trim.ct", "must be positive");
    }
    if (t.type == TrimType::Moments) {
      t.roll_Nm = number_or(n, "roll_Nm", "flight.trim", 0.0);
      t.pitch_Nm = number_or(n, "pitch_Nm", "flight.trim", 0.0);
    }
    if (t.type == TrimType::Propulsive) {
      t.weight_N = required(n, "weight_N", "flight.trim");
      t.drag_area_m2 = required(n, "drag_area_m2", "flight.trim");
      if (!(t.weight_N > 0)) fail("flight.trim.weight_N", "must be positive");
      if (t.drag_area_m2 < 0) fail("flight.trim.drag_area_m2", "must not be negative");
    }
    if (const YAML::Node c = n["controls"]) {
      if (!c.IsMap()) fail("flight.trim.controls", "expected {theta0_deg, theta1c_deg, theta1s_deg}");
      t.theta0_deg = number_or(c, "theta0_deg", "flight.trim.controls", 0.0);
      t.theta1c_deg = number_or(c, "theta1c_deg", "flight.trim.controls", 0.0);
      t.theta1s_deg = number_or(c, "theta1s_deg", "flight.trim.controls", 0.0);
      t.controls_given = true;
    } else if (t.type == TrimType::None) {
      fail("flight.trim.controls", "missing (trim type none flies the given controls)");
    }
    return t;
  }

  FlightSpec flight(const YAML::Node& n) const {
    FlightSpec f;
    if (!n.IsMap()) fail("flight", "expected a mapping");
    if ((n["mu"] ? 1 : 0) + (n["speed"] ? 1 : 0) > 1) fail("flight", "give one of mu, speed");
    if (n["mu"]) {
      f.mu = number(n["mu"], "flight.mu");
      if (*f.mu < 0 || *f.mu > 1.0) fail("flight.mu", "advance ratio outside [0, 1]");
    }
    if (n["speed"]) {
      f.speed = number(n["speed"], "flight.speed");
      if (*f.speed < 0) fail("flight.speed", "must not be negative");
    }
    f.shaft_deg = number_or(n, "shaft_deg", "flight", 0.0);
    if (std::abs(f.shaft_deg) >= 90) fail("flight.shaft_deg", "must lie within +-90 deg");
    if (!n["trim"]) fail("flight.trim", "missing ({type: none | wind_tunnel | moments | propulsive, ...})");
    f.trim = trim(n["trim"]);
    return f;
  }

  ManoeuvreSpec manoeuvre(const YAML::Node& n) const {
    ManoeuvreSpec m;
    if (!n.IsMap()) fail("manoeuvre", "expected a mapping (duration_s, t_s and the histories)");
    m.duration_s = required(n, "duration_s", "manoeuvre");
    m.t_s = list(n["t_s"], "manoeuvre.t_s");
    auto history = [&](const char* key) {
      return n[key] ? list(n[key], fmt::format("manoeuvre.{}", key)) : std::vector<double>{};
    };
    m.pitch_rate_deg_s = history("pitch_rate_deg_s");
    m.load_factor = history("load_factor");
    m.theta0_deg = history("theta0_deg");
    m.theta1c_deg = history("theta1c_deg");
    m.theta1s_deg = history("theta1s_deg");
    validate(m, y.file());
    return m;
  }
};

}  // namespace

bool has_aero_blocks(const YAML::Node& doc) {
  for (const std::string& k : aero_keys())
    if (k != "gravity" && doc[k]) return true;
  return false;
}

const std::vector<std::string>& aero_keys() {
  static const std::vector<std::string> k{"aero",     "air",     "inflow",    "hover",   "flight",
                                          "rotation", "gravity", "manoeuvre", "airframe"};
  return k;
}

void declare_aero_keys(KeySchema& s) {
  s.add("", {"aero", "air", "inflow", "hover", "flight", "rotation", "gravity", "manoeuvre", "airframe"});
  s.add("aero", {"chord", "twist", "pitch_axis", "root_cutout", "airfoils", "tip_loss", "compressibility", "unsteady"});
  s.add("aero.chord", {"r", "m"});
  s.add("aero.twist", {"r", "deg"});
  s.add("aero.pitch_axis", {"r", "x_c"});
  s.add("aero.airfoils[]", {"r", "table", "builtin", "lift_slope", "cd0"});
  s.add_block("aero.airfoils[]", "dynamic_stall");  // read_dynamic_stall checks its own keys
  s.add("air", {"density", "speed_of_sound"});
  s.add("inflow", {"model", "lambda_i", "harmonics", "free", "turns", "azimuth_step_deg", "core_radius_chords"});
  s.add("hover", {"collective_deg", "ct"});
  for (const char* l : {"hover.collective_deg", "hover.ct"}) s.add(l, {"from", "to", "steps"});
  s.add("flight", {"mu", "speed", "shaft_deg", "trim"});
  s.add("flight.trim", {"type", "ct", "roll_Nm", "pitch_Nm", "weight_N", "drag_area_m2", "controls"});
  s.add("flight.trim.controls", {"theta0_deg", "theta1c_deg", "theta1s_deg"});
  s.add("manoeuvre", {"duration_s", "t_s", "pitch_rate_deg_s", "load_factor", "theta0_deg", "theta1c_deg", "theta1s_deg"});
}

std::optional<double> read_gravity(const YAML::Node& doc, const StrictYaml& y) {
  if (!doc["gravity"]) return std::nullopt;
  const double g = y.number(doc["gravity"], "gravity");
  if (g < 0) y.fail("gravity", fmt::format("{} m/s^2: must not be negative (0: no gravity)", g));
  // Legal but suspicious: not Earth's (9.78..9.83 m/s^2 at sea level), e.g. a value in cm/s^2 or g.
  if (g != 0.0 && (g < 9.7 || g > 9.9))
    y.warn(fmt::format("gravity: {} m/s^2 is not Earth's (9.78..9.83 m/s^2): check the units", g));
  return g;
}

void read_aero_blocks(const YAML::Node& doc, const StrictYaml& y, const fs::path& dir, RotorFile& out) {
  const Rd rd{y};
  aero::RotorAero in;
  if (!doc["aero"]) rd.fail("aero", "missing (hover and flight need the blade's chord and airfoils)");
  in.lifting_line = rd.aero(doc["aero"], dir);
  if (const YAML::Node a = doc["air"]) {
    if (!a.IsMap()) rd.fail("air", "expected {density, speed_of_sound}");
    if (!a["density"] || !a["speed_of_sound"])
      rd.warn(fmt::format("air: {} not given: the ISA sea-level value is used ({})", !a["density"] ? "density" : "speed_of_sound",
                          !a["density"] ? "1.225 kg/m^3" : "340.3 m/s"));
    in.air.density = rd.number_or(a, "density", "air", in.air.density);
    in.air.speed_of_sound = rd.number_or(a, "speed_of_sound", "air", in.air.speed_of_sound);
    if (!(in.air.density > 0)) rd.fail("air.density", "must be positive");
    if (!(in.air.speed_of_sound > 0)) rd.fail("air.speed_of_sound", "must be positive");
    out.aero_defaults.density = !a["density"];
    out.aero_defaults.speed_of_sound = !a["speed_of_sound"];
  } else {
    out.aero_defaults.density = out.aero_defaults.speed_of_sound = true;
    rd.warn("air: not given: ISA sea level is used (density 1.225 kg/m^3, speed of sound 340.3 m/s)");
  }
  if (doc["inflow"]) {
    in.inflow = rd.inflow(doc["inflow"]);
    if (in.inflow.kind == InflowKind::VortexWake) {
      const double R = out.rotor.blade.radius;
      const std::vector<double>& rc = in.lifting_line.chord_m.r;
      in.wake = rd.wake(doc["inflow"], out.rotor.blades, in.lifting_line.chord_m.at(rc.empty() ? 1.0 : rc.back()) / R);
    }
  } else
    rd.warn("inflow: not given: uniform momentum inflow is used");
  out.aero_defaults.inflow = !doc["inflow"];
  const YAML::Node ab = doc["aero"];
  out.aero_defaults.tip_loss = !ab["tip_loss"];
  out.aero_defaults.compressibility = !ab["compressibility"];
  out.aero_defaults.unsteady = !ab["unsteady"];
  out.aero_defaults.gravity = !doc["gravity"];
  if (doc["hover"]) out.hover = rd.hover(doc["hover"]);
  if (doc["flight"]) out.flight = rd.flight(doc["flight"]);
  if (doc["manoeuvre"]) {
    if (!doc["flight"]) rd.fail("manoeuvre", "needs the flight block (the trimmed condition it starts from)");
    out.manoeuvre = rd.manoeuvre(doc["manoeuvre"]);
  }
  if (const YAML::Node r = doc["rotation"]) {
    const std::string v = rd.word(r, "rotation");
    if (v == "clockwise")
      in.clockwise = true;
    else if (v != "counterclockwise")
      rd.fail("rotation", fmt::format("unknown rotation '{}' (counterclockwise or clockwise)", v));
  }
  out.aeroelastic = dyn::AeroelasticInputs{std::move(in), read_gravity(doc, y).value_or(0.0), nullptr};
  if (const YAML::Node a = doc["airframe"]) {
    // The airframe the hub sits on (FORMATS.md section 12), for `cbm flight --coupled`; its own
    // reader names its file in errors.
    const fs::path file = dir / rd.word(a, "airframe");
    std::vector<std::string> warnings;
    out.aeroelastic->airframe = std::make_shared<const dyn::AirframeModel>(dyn::read_airframe(file, &warnings));
    for (const std::string& w : warnings) rd.warn(w);
  }
}

}  // namespace detail
}  // namespace cbm::rotor
