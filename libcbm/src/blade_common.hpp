#pragma once
// Private: what SONATA and windIO blade files share (FORMATS.md section 2): tables on grids, the beam
// axis, the top-level airfoils, the airfoil of a station (labels blended linearly in r, as SONATA's
// interp_airfoil_position does), the station list.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cbm/cbm/blade.hpp"
#include "yaml_util.hpp"

namespace cbm::section::detail {

/// A `{grid, values}` table interpolated linearly (SONATA's interp1d for chord, twist, pitch axis),
/// constant beyond its ends.
struct Table {
  std::vector<double> grid, values;
  double at(double r) const;
};

/// A non-empty list of finite numbers at key path `path`.
std::vector<double> numbers(const YamlCtx& ctx, const YAML::Node& n, const std::string& path);
/// `parent.key` as a table: grid strictly increasing, values of the same length.
Table table(const YamlCtx& ctx, const YAML::Node& parent, const std::string& key, const std::string& path);
/// The table of node `n` itself (key path `path`); `extra` keys beside grid and values are allowed
/// (windIO's `fixed`).
Table table_of(const YamlCtx& ctx, const YAML::Node& n, const std::string& path, YamlCtx::Keys extra = {});

/// The beam axis of outer_shape_bem (see BladeAxis).
std::optional<BladeAxis> read_blade_axis(const YamlCtx& ctx, const YAML::Node& shape, const std::string& sp);

/// The top-level `airfoils` list (name, coordinates or naca); `ignored` keys are known and skipped.
std::vector<Airfoil> read_airfoils(const YamlCtx& ctx, const YAML::Node& root, YamlCtx::Keys ignored);

/// outer_shape_bem.airfoil_position: labels on a grid.
struct AirfoilPositions {
  std::vector<double> grid;
  std::vector<std::string> labels;
  std::string path;  // key path, for messages
};
AirfoilPositions read_airfoil_positions(const YamlCtx& ctx, const YAML::Node& shape, const std::string& sp);
/// The airfoil at r: the labelled airfoils of the enclosing grid interval blended linearly in r.
Airfoil station_airfoil(const YamlCtx& ctx, const AirfoilPositions& pos, const std::vector<Airfoil>& airfoils, double r);

/// "<blade>_r<1000 r>": the section name of a station.
std::string station_name(const std::string& blade, double r);

}  // namespace cbm::section::detail
