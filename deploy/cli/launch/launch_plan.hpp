#pragma once
// What the launcher needs from a scenario file of any mission kind: the
// agents to start (one process each), the clock's step and limit, and the
// loaded scenario itself (named after the file when it has no name) for
// writing the run folder afterwards. `covernet sim` takes its scenario from
// here too, so both commands name and load it alike.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "area/area_scenario.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/mission/fault.hpp"
#include "core/mission/mission_kind.hpp"
#include "ropeway/ropeway_scenario.hpp"
#include "scatter/scatter_scenario.hpp"

namespace covernet::cli {

struct LaunchPlan {
  core::MissionKind kind = core::MissionKind::area;
  std::string name;  // the scenario's name, else the file's stem
  double dt = 0.5;
  std::uint64_t limit_step = 0;
  std::vector<core::AgentSpec> agents;
  std::vector<core::Fault> faults;               // the scenario's `faults:`, any kind
  std::optional<core::AreaScenario> area;        // set for kind area
  std::optional<core::ScatterScenario> scatter;  // set for kind scatter
  std::optional<core::RopewayScenario> ropeway;  // set for kind ropeway
};

// Throws core::ScenarioError for a bad scenario file.
LaunchPlan load_launch_plan(const std::string& path);

}  // namespace covernet::cli
