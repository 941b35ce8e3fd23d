#pragma once
// Strict reading of YAML, the one policy of every file kind (rotor, layup, blade: SONATA and windIO,
// study, airframe, unsteady constants). Every error names the file and the key path; numbers must be
// finite, counts integers; unknown keys are warnings, with the nearest known key when one is close
// (`lag_dampr` -> `lag_damper`); a key given twice in one mapping is an error (yaml-cpp reads the
// first value, PyYAML and so SONATA the last: the same file would mean two things); a document
// larger than kMaxYamlBytes, or whose aliases expand to more than kMaxYamlNodes nodes (a "billion
// laughs" of nested aliases), is refused before any reader walks it.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cbm/core/types.hpp"

namespace cbm {

/// Limits of a YAML document: its size [bytes] and its nodes with every alias expanded [-]. Real
/// inputs stay far below (the windIO file of the IEA 15 MW blade used in the tests: 0.2 MB, 1.8e4
/// nodes); a 2 KB file of nested aliases expands to 1e10 nodes, whose walk would take hours, and is
/// stopped after 2e6 (a fraction of a second).
inline constexpr std::size_t kMaxYamlBytes = 64u << 20;
inline constexpr std::size_t kMaxYamlNodes = 2'000'000;

class StrictYaml {
 public:
  StrictYaml(std::string file, std::vector<std::string>* warnings) : file_(std::move(file)), warnings_(warnings) {}
  /// The file the errors and warnings name.
  const std::string& file() const { return file_; }

  /// Throws InputError(file(), item, problem).
  [[noreturn]] void fail(const std::string& item, const std::string& problem) const;
  /// Adds "file: text" to the warnings (once: a repeated warning is dropped; nothing when there is no list).
  void warn(const std::string& text) const;

  /// A finite number at `path`.
  double number(const YAML::Node& n, const std::string& path) const;
  /// parent[key] as a number, or `def` when the key is absent.
  double number_or(const YAML::Node& parent, const char* key, const std::string& path, double def) const;
  /// parent[key] as a number; missing is an error naming path.key.
  double required(const YAML::Node& parent, const char* key, const std::string& path) const;
  /// An integer (a number without fraction) in [lo, hi].
  int integer(const YAML::Node& n, const std::string& path, int lo, int hi) const;
  /// A list of finite numbers (of `size` entries when size > 0).
  std::vector<double> list(const YAML::Node& n, const std::string& path, std::size_t size = 0) const;
  /// Six rows of six finite numbers.
  Matrix6d matrix(const YAML::Node& n, const std::string& path) const;
  /// A scalar text.
  std::string text(const YAML::Node& n, const std::string& path) const;
  /// The warning for a key no reader knows: `path` (its full key path) and its line, and `nearest`
  /// (from nearest_key) when not empty.
  void warn_unknown_key(const YAML::Node& key, const std::string& path, const std::string& nearest) const;

 private:
  std::string file_;
  std::vector<std::string>* warnings_;
};

/// The known key closest to `key`, when it is a near miss (up to two edits, fewer than a third of
/// the key's letters), else "".
std::string nearest_key(const std::string& key, const std::set<std::string>& known);

/// The keys the readers know at each mapping level of a rotor file. Levels are key paths with "[]"
/// for the entries of a list: "" (top), "blade", "blade.stations[]", "root.articulated", ...
class KeySchema {
 public:
  /// Keys read at `level`.
  void add(const std::string& level, std::initializer_list<const char*> keys);
  /// A key at `level` whose value another reader checks itself (or a block read elsewhere): known
  /// here, and nothing inside it is looked at.
  void add_block(const std::string& level, const std::string& key);
  /// Warns (through ctx) once for every key of the document that no level knows, naming its path and
  /// the closest known key of its level when there is one.
  void check(const YAML::Node& root, const StrictYaml& ctx) const;

 private:
  /// check() of one mapping n at schema level `level`, shown in warnings as the key path `shown`; recurses
  /// into mappings and list entries ("[]" levels) except the opaque blocks. Not a mapping or unknown level: nothing.
  void check_map(const YAML::Node& n, const std::string& level, const std::string& shown, const StrictYaml& ctx) const;
  std::map<std::string, std::set<std::string>> keys_;
  std::set<std::string> blocks_;  // "level.key" of opaque blocks
};

/// Loads the file; malformed YAML and a key given twice in one mapping are errors with their line.
YAML::Node load_strict_yaml(const StrictYaml& ctx);
/// The same for YAML (or JSON) text that is not in a file (a Python dict); ctx.file() names it.
YAML::Node parse_strict_yaml(const StrictYaml& ctx, const std::string& text);

}  // namespace cbm
