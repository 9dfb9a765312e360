#include "area/area_host_links.hpp"

#include <set>
#include <string>

#include "area/area_mission.hpp"

namespace covernet::core {

// Every link of the mission (AreaMission::links(): each SN to the GN of its
// part, every GN to the gateway, the gateway to the ground station) whose two
// ends are among `agents`.
std::vector<HostLink> area_host_links(const std::vector<AgentSpec>& agents, const AreaScenario& scenario) {
  std::set<std::string> hosts;
  for (const AgentSpec& a : agents) hosts.insert(a.id);
  std::vector<HostLink> links;
  const AreaMission mission(scenario);
  for (const AreaLink& l : mission.links()) {
    if (hosts.count(l.from) && hosts.count(l.to)) links.push_back({l.kind, l.from, l.to, l.spec});
  }
  return links;
}

}  // namespace covernet::core
