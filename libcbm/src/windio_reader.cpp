// windIO blade files (FORMATS.md section 2): the key sets of the WISDEM/windIO turbine ontology read
// into grids (windio_reader.hpp); the stations are built by windio_station.cpp.
//
// Sources of the keys and their units: windIO v1 (IEAWindTask37/windIO, docs/source/blade.rst and
// windIO/schemas/turbine/IEAontology_schema.yaml: twist, rotation and fiber_orientation in rad,
// pitch_axis as x/c, offset_y_pa [m]) and the v2 key set of its converter (windIO/converters/
// v1p0_v2p0.py: section_offset_x = pitch_axis * chord [m], twist and rotation in deg,
// offset_y_ref_axis, elastic_properties_mb.stiffness_matrix, hub cone_angle in deg).
#include "windio_reader.hpp"
#include "cbm/core/constants.hpp"
#include "geom_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string_view>

namespace cbm::section::detail {
namespace {

constexpr std::string_view kTopKeys[] = {"name", "components", "airfoils", "materials"};
constexpr std::string_view kTopIgnored[] = {"description", "comments", "assembly",       "control",  "environment",
                                            "costs",       "bos",      "windIO_version", "actuators"};
constexpr std::string_view kComponentsKeys[] = {"blade", "hub"};
constexpr std::string_view kComponentsIgnored[] = {"nacelle",           "tower",   "monopile",   "jacket", "foundation",
                                                   "floating_platform", "mooring", "drivetrain", "yaw"};
constexpr std::string_view kBladeKeys[] = {"outer_shape_bem", "internal_structure_2d_fem", "elastic_properties_mb"};
constexpr std::string_view kBladeIgnored[] = {"name", "description", "lofted_shape"};
constexpr std::string_view kShapeKeys[] = {"airfoil_position", "chord",         "twist", "pitch_axis",
                                           "section_offset_x", "reference_axis"};
constexpr std::string_view kShapeIgnored[] = {
    "rthick", "t/c", "L/D", "c_d", "stall_margin", "section_offset_y", "beam_reference_axis"};
constexpr std::string_view kInternalKeys[] = {"webs", "layers"};
constexpr std::string_view kInternalIgnored[] = {"reference_axis", "root", "joint"};
constexpr std::string_view kWebKeys[] = {"name", "start_nd_arc", "end_nd_arc", "rotation", "offset_y_pa", "offset_y_ref_axis"};
constexpr std::string_view kWebIgnored[] = {"curvature"};
constexpr std::string_view kLayerKeys[] = {
    "name",  "material",        "thickness", "n_plies",  "fiber_orientation", "start_nd_arc",      "end_nd_arc",
    "width", "midpoint_nd_arc", "side",      "rotation", "offset_y_pa",       "offset_y_ref_axis", "web"};
constexpr std::string_view kAirfoilIgnored[] = {"description",        "comment", "relative_thickness",
                                                "aerodynamic_center", "polars",  "rthick"};
constexpr std::string_view kFixedKey[] = {"fixed"};

// Every 0.05 when neither --stations nor elastic_properties_mb gives the stations (FORMATS.md 5).
constexpr double kDefaultStationStep = 0.05;

enum class Version { V1, V2 };

GridValue grid_value(const YamlCtx& ctx, const YAML::Node& n, const std::string& path, double scale = 1.0) {
  GridValue g;
  g.path = path;
  if (!n || n.IsNull()) return g;
  Table t = table_of(ctx, n, path, kFixedKey);
  for (double& v : t.values) v *= scale;
  g.f.emplace(t.grid, t.values);
  return g;
}

ArcBound arc_bound(const YamlCtx& ctx, const YAML::Node& n, const std::string& path) {
  ArcBound b;
  if (!n || n.IsNull()) return b;
  if (!n.IsMap()) ctx.fail(path, "expected a mapping {grid, values} or {fixed: ...}");
  if (const YAML::Node f = n["fixed"]) {
    const std::string v = ctx.text(f, path + ".fixed");
    if (v == "TE")
      b.fixed = ArcFixed::TrailingEdge;
    else if (v == "LE")
      b.fixed = ArcFixed::LeadingEdge;
    else
      b.fixed = ArcFixed::Layer, b.layer = v;
  }
  if (n["grid"] || n["values"])
    b.values = grid_value(ctx, n, path);
  else
    ctx.check_keys(n, path, kFixedKey);
  return b;
}

Placement placement(const YamlCtx& ctx, const YAML::Node& n, const std::string& path, Version version) {
  Placement p;
  const double deg = version == Version::V2 ? kDeg : 1.0;  // rotation to rad
  p.start = arc_bound(ctx, n["start_nd_arc"], path + ".start_nd_arc");
  p.end = arc_bound(ctx, n["end_nd_arc"], path + ".end_nd_arc");
  p.width = grid_value(ctx, n["width"], path + ".width");
  if (const YAML::Node m = n["midpoint_nd_arc"]) {
    const ArcBound mb = arc_bound(ctx, m, path + ".midpoint_nd_arc");
    if (mb.fixed == ArcFixed::LeadingEdge)
      p.midpoint_le = true;
    else if (mb.fixed != ArcFixed::None)
      ctx.fail(path + ".midpoint_nd_arc.fixed", "only LE is a fixed midpoint");
    p.midpoint = mb.values;
  }
  if (const YAML::Node rot = n["rotation"]) {
    if (rot.IsMap() && rot["fixed"]) {
      const std::string v = ctx.text(rot["fixed"], path + ".rotation.fixed");
      if (v != "twist") ctx.fail(path + ".rotation.fixed", "expected 'twist', got '" + v + "'");
      p.rotation_twist = true;
    }
    if (!p.rotation_twist)
      p.rotation = grid_value(ctx, rot, path + ".rotation", deg);
    else if (rot["grid"])
      grid_value(ctx, rot, path + ".rotation");  // checked, but the twist defines it
  }
  const char* off = n["offset_y_ref_axis"] ? "offset_y_ref_axis" : "offset_y_pa";
  p.offset = grid_value(ctx, n[off], path + "." + off);
  if (const YAML::Node s = n["side"]) {
    const std::string v = ctx.text(s, path + ".side");
    if (v == "suction" || v == "SS")
      p.side = Side::Suction;
    else if (v == "pressure" || v == "PS")
      p.side = Side::Pressure;
    else
      ctx.fail(path + ".side", "expected suction or pressure, got '" + v + "'");
  }
  return p;
}

std::vector<double> default_stations(const YAML::Node& blade) {
  // v1: elastic_properties_mb.six_x_six.stiff_matrix.grid; v2: elastic_properties_mb.stiffness_matrix.grid.
  const YAML::Node e = blade["elastic_properties_mb"];
  YAML::Node grid;
  if (e && e["six_x_six"] && e["six_x_six"]["stiff_matrix"])
    grid = e["six_x_six"]["stiff_matrix"]["grid"];
  else if (e && e["stiffness_matrix"])
    grid = e["stiffness_matrix"]["grid"];
  std::vector<double> out;
  if (grid && grid.IsSequence())
    for (const auto& v : grid) out.push_back(v.as<double>());
  if (out.empty())
    for (int k = 0; k * kDefaultStationStep <= 1.0 + detail::kParamRounding; ++k)
      out.push_back(std::min(1.0, k * kDefaultStationStep));
  return out;
}

}  // namespace

bool is_windio_blade(const YAML::Node& root) {
  if (!root.IsMap() || !root["components"] || !root["components"].IsMap()) return false;
  const YAML::Node b = root["components"]["blade"];
  if (!b || !b.IsMap() || !b["internal_structure_2d_fem"] || !b["internal_structure_2d_fem"].IsMap()) return false;
  const YAML::Node i = b["internal_structure_2d_fem"];
  return i["layers"] && !i["sections"];
}

BladeSpec parse_windio_blade(const YAML::Node& root, const std::string& source, const BladeReadOptions& options) {
  BladeSpec out;
  YamlCtx ctx{source, &out.warnings};
  ctx.check_keys(root, "", kTopKeys, kTopIgnored);
  out.source = source;
  out.format = BladeFormat::WindIO;
  WindioBlade w;
  w.source = source;
  w.name = out.name = root["name"] ? ctx.text(root["name"], "name") : "blade";
  // The name becomes a file name: keep it short and plain ("IEA 15MW Offshore ..." -> IEA_15MW_...).
  std::string plain;
  for (char c : out.name.substr(0, out.name.find(',')))
    plain += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  w.name = out.name = plain.empty() ? "blade" : plain;

  const MaterialTable materials = parse_materials(ctx, ctx.require(root, "materials", ""), "materials");
  w.materials = materials.valid;
  std::map<std::string, double> ply_t;  // windIO's ply thickness of each material [m]
  for (const auto& m : root["materials"])
    if (m.IsMap() && m["name"] && m["ply_t"]) ply_t[m["name"].as<std::string>()] = ctx.number(m["ply_t"], "materials.ply_t");
  w.airfoils = read_airfoils(ctx, root, kAirfoilIgnored);

  const YAML::Node components = ctx.require(root, "components", "");
  ctx.check_keys(components, "components", kComponentsKeys, kComponentsIgnored);
  const std::string bp = "components.blade";
  const YAML::Node bl = ctx.require(components, "blade", "components");
  ctx.check_keys(bl, bp, kBladeKeys, kBladeIgnored);
  const std::string sp = bp + ".outer_shape_bem";
  const YAML::Node shape = ctx.require(bl, "outer_shape_bem", bp);
  ctx.check_keys(shape, sp, kShapeKeys, kShapeIgnored);
  const Version version = shape["section_offset_x"] && !shape["pitch_axis"] ? Version::V2 : Version::V1;
  w.chord = table(ctx, shape, "chord", sp);
  w.twist_rad = table(ctx, shape, "twist", sp);
  if (version == Version::V2) {
    for (double& t : w.twist_rad.values) t *= kDeg;
    // section_offset_x [m] on its own grid: as x/c on the union with the chord grid.
    const Table off = table(ctx, shape, "section_offset_x", sp);
    w.pitch_axis.grid = off.grid;
    for (std::size_t k = 0; k < off.grid.size(); ++k) w.pitch_axis.values.push_back(off.values[k] / w.chord.at(off.grid[k]));
  } else {
    w.pitch_axis = table(ctx, shape, "pitch_axis", sp);
  }
  for (double c : w.chord.values)
    if (!(c > 0.0)) ctx.fail(sp + ".chord.values", "chord must be positive");
  out.axis = read_blade_axis(ctx, shape, sp);
  w.airfoil_positions = read_airfoil_positions(ctx, shape, sp);

  const std::string ip = bp + ".internal_structure_2d_fem";
  const YAML::Node internal = ctx.require(bl, "internal_structure_2d_fem", bp);
  ctx.check_keys(internal, ip, kInternalKeys, kInternalIgnored);
  if (const YAML::Node webs = internal["webs"]; webs && !webs.IsNull()) {
    if (!webs.IsSequence()) ctx.fail(ip + ".webs", "expected a list");
    for (std::size_t k = 0; k < webs.size(); ++k) {
      WindioWeb web;
      const std::string p = ip + ".webs[" + std::to_string(k) + "]";
      ctx.check_keys(webs[k], p, kWebKeys, kWebIgnored);
      web.name = ctx.text(ctx.require(webs[k], "name", p), p + ".name");
      web.path = p + " '" + web.name + "'";
      web.place = placement(ctx, webs[k], web.path, version);
      w.webs.push_back(std::move(web));
    }
  }
  const YAML::Node layers = ctx.require(internal, "layers", ip);
  if (!layers.IsSequence()) ctx.fail(ip + ".layers", "expected a list");
  for (std::size_t k = 0; k < layers.size(); ++k) {
    WindioLayer l;
    const std::string p = ip + ".layers[" + std::to_string(k) + "]";
    ctx.check_keys(layers[k], p, kLayerKeys);
    l.name = ctx.text(ctx.require(layers[k], "name", p), p + ".name");
    l.path = p + " '" + l.name + "'";
    const std::string mat = ctx.text(ctx.require(layers[k], "material", l.path), l.path + ".material");
    l.material = material_index(ctx, materials, mat, l.path + ".material");
    l.thickness = grid_value(ctx, layers[k]["thickness"], l.path + ".thickness");
    l.n_plies = grid_value(ctx, layers[k]["n_plies"], l.path + ".n_plies");
    if (!l.thickness && !l.n_plies) ctx.fail(l.path, "needs thickness or n_plies");
    if (!l.thickness) {
      const auto it = ply_t.find(mat);
      if (it == ply_t.end() || !(it->second > 0.0))
        ctx.fail(l.path + ".n_plies", "material '" + mat + "' has no ply_t to turn plies into a thickness");
      l.ply_t = it->second;
    }
    l.orientation = grid_value(ctx, layers[k]["fiber_orientation"], l.path + ".fiber_orientation");
    if (const YAML::Node wn = layers[k]["web"]) {
      l.web = ctx.text(wn, l.path + ".web");
      const bool known = std::any_of(w.webs.begin(), w.webs.end(), [&](const WindioWeb& x) { return x.name == l.web; });
      if (!known) ctx.fail(l.path + ".web", "unknown web '" + l.web + "'");
    }
    l.place = placement(ctx, layers[k], l.path, version);
    w.layers.push_back(std::move(l));
  }
  for (const WindioLayer& l : w.layers)
    for (const ArcBound* b : {&l.place.start, &l.place.end})
      if (b->fixed == ArcFixed::Layer &&
          std::none_of(w.layers.begin(), w.layers.end(), [&](const WindioLayer& x) { return x.name == b->layer; }))
        ctx.fail(l.path, "fixed to unknown layer '" + b->layer + "'");

  if (const YAML::Node hub = components["hub"]; hub && hub.IsMap() && hub["diameter"]) {
    HubSpec h;
    h.radius = 0.5 * ctx.number(hub["diameter"], "components.hub.diameter");
    if (hub["cone_angle"]) {
      const double c = ctx.number(hub["cone_angle"], "components.hub.cone_angle");
      h.cone_deg = version == Version::V2 ? c : rad_to_deg(c);
      h.cone_given = true;
    }
    out.hub = h;
  }

  std::vector<double> stations = options.stations.empty() ? default_stations(bl) : options.stations;
  std::sort(stations.begin(), stations.end());
  stations.erase(std::unique(stations.begin(), stations.end()), stations.end());
  for (double r : stations) {
    if (!(r >= 0.0 && r <= 1.0)) ctx.fail("stations", "r/R = " + std::to_string(r) + " outside [0, 1]");
    BladeStation st;
    st.r = r;
    st.section = windio_station(ctx, w, r, SectionSpec{}.mesh_resolution);
    out.stations.push_back(std::move(st));
  }
  warn_unused_invalid(ctx, materials);
  return out;
}

}  // namespace cbm::section::detail
