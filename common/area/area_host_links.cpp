#include "area/area_host_links.hpp"

#include <string>

#include "core/step/agent_roles.hpp"

namespace covernet::core {

std::vector<HostLink> area_host_links(const std::vector<AgentSpec>& agents, const AreaScenario& scenario) {
  std::string gn;
  std::string gateway;
  std::string ground;
  for (const AgentSpec& a : agents) {
    if (a.role == kGnRole) gn = a.id;
    if (a.role == kGatewayRole) gateway = a.id;
    if (a.role == kGroundStationRole) ground = a.id;
  }
  std::vector<HostLink> links;
  for (const AgentSpec& a : agents) {
    if (a.role == kSnRole && !gn.empty()) links.push_back({"sn_gn", a.id, gn, scenario.sn_gn});
  }
  if (!gn.empty() && !gateway.empty()) links.push_back({"gn_gateway", gn, gateway, scenario.gn_gateway});
  if (!gateway.empty() && !ground.empty()) {
    links.push_back({"gateway_ground", gateway, ground, scenario.gateway_ground});
  }
  return links;
}

}  // namespace covernet::core
