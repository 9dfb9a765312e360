#include "core/mission/mission_kind.hpp"

#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

std::string read_mission_kind_file(const std::string& path, const std::vector<std::string>& kinds) {
  YamlReader root = YamlReader::load_file(path);
  return root.optional_choice("kind", kinds, kinds.front());
}

}  // namespace covernet::core
