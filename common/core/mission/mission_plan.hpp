#pragma once
// What the launcher needs from a scenario file of any mission kind: the
// agents to start (one process each), the clock's step and limit, the faults
// to inject and the links between hosts that a real network must impair.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/dtn/contact_model.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/mission/fault.hpp"

namespace covernet::core {

// One scenario link between two hosts (for area's sn_gn: one per SN).
struct HostLink {
  std::string link;  // the scenario key: sn_gn, gn_gateway, gateway_ground
  std::string a;     // agent ids
  std::string b;
  LinkSpec spec;
};

struct MissionPlan {
  std::string name;  // the scenario's name, else the file's stem
  double dt = 0.5;
  std::uint64_t limit_step = 0;
  std::vector<AgentSpec> agents;
  std::vector<Fault> faults;    // the scenario's `faults:`
  std::vector<HostLink> links;  // empty: the kind's hosts talk over clean links
};

// The plan every kind shares, from its loaded scenario (with `name`, `dt`,
// `limit_step()` and `faults`) and its mission wiring (`Mission(scenario).agents()`).
// A scenario without a name is named after its file, here, so that `sim`
// and `run` name it alike.
template <class Mission, class Scenario>
MissionPlan plan_mission(Scenario& scenario, const std::string& path) {
  if (scenario.name.empty()) scenario.name = std::filesystem::path(path).stem().string();
  MissionPlan plan;
  plan.name = scenario.name;
  plan.dt = scenario.dt;
  plan.limit_step = scenario.limit_step();
  plan.agents = Mission(scenario).agents();
  plan.faults = scenario.faults;
  return plan;
}

}  // namespace covernet::core
