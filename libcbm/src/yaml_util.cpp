#include "yaml_util.hpp"

namespace cbm::section::detail {

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  return parse_strict_yaml(StrictYaml(source, nullptr), text);
}

}  // namespace cbm::section::detail
