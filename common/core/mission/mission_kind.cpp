#include "core/mission/mission_kind.hpp"

#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

MissionKind read_mission_kind_file(const std::string& path) {
  YamlReader root = YamlReader::load_file(path);
  return root.optional_choice("kind", {"area", "scatter"}, "area") == "scatter" ? MissionKind::scatter
                                                                               : MissionKind::area;
}

}  // namespace covernet::core
