#include "kinds/mission_kind_registry.hpp"

#include <algorithm>

#include "area/process/area_kind.hpp"
#include "core/mission/mission_kind.hpp"
#include "ropeway/process/ropeway_kind.hpp"
#include "scatter/process/scatter_kind.hpp"

namespace covernet::process {

const std::vector<const MissionKindSupport*>& mission_kinds() {
  static const std::vector<const MissionKindSupport*> kinds{&area_kind(), &scatter_kind(), &ropeway_kind()};
  return kinds;
}

std::string mission_kind_names() {
  std::string names;
  const std::vector<const MissionKindSupport*>& kinds = mission_kinds();
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (i > 0) names += i + 1 == kinds.size() ? " or " : ", ";
    names += kinds[i]->name();
  }
  return names;
}

const MissionKindSupport& mission_kind_of_file(const std::string& path) {
  std::vector<std::string> names;
  for (const MissionKindSupport* kind : mission_kinds()) names.push_back(kind->name());
  const std::string name = core::read_mission_kind_file(path, names);
  return **std::find_if(mission_kinds().begin(), mission_kinds().end(),
                        [&](const MissionKindSupport* kind) { return kind->name() == name; });
}

std::unique_ptr<const LoadedMission> load_mission(const std::string& path) {
  return mission_kind_of_file(path).load(path);
}

}  // namespace covernet::process
