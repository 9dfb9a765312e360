#pragma once
// Which hosts each of an area scenario's links joins, for `covernet run
// --netns` to impair real packets between them.

#include <vector>

#include "area/area_scenario.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/mission/mission_plan.hpp"

namespace covernet::core {

// Every host pair a scenario link joins, from the mission's agents: each SN
// with the GN, the GN with the gateway, the gateway with the ground station.
std::vector<HostLink> area_host_links(const std::vector<AgentSpec>& agents, const AreaScenario& scenario);

}  // namespace covernet::core
