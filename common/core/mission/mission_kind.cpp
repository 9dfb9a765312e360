#include "core/mission/mission_kind.hpp"

#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

MissionKind read_mission_kind_file(const std::string& path) {
  YamlReader root = YamlReader::load_file(path);
  const std::string kind = root.optional_choice("kind", {"area", "scatter", "ropeway"}, "area");
  if (kind == "scatter") return MissionKind::scatter;
  if (kind == "ropeway") return MissionKind::ropeway;
  return MissionKind::area;
}

}  // namespace covernet::core
