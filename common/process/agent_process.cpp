#include "process/agent_process.hpp"

#include <string>

#include "core/mission/mission_kind.hpp"
#include "core/scenario/scenario_error.hpp"
#include "process/area_agent_process.hpp"
#include "process/scatter_agent_process.hpp"

namespace covernet::process {

namespace {
// The value of --scenario, without parsing the rest (each body parses all).
std::string scenario_argument(int argc, char** argv) {
  const std::string flag = "--scenario";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == flag && i + 1 < argc) return argv[i + 1];
    if (arg.rfind(flag + "=", 0) == 0) return arg.substr(flag.size() + 1);
  }
  return {};
}
}  // namespace

int run_agent_process(int argc, char** argv, const char* role) {
  const std::string scenario = scenario_argument(argc, argv);
  bool scatter = false;
  try {
    scatter = !scenario.empty() && core::read_mission_kind_file(scenario) == core::MissionKind::scatter;
  } catch (const core::ScenarioError&) {
    // Unreadable or a bad kind: the area body reports it with its usual message.
  }
  return scatter ? run_scatter_agent(argc, argv, role) : run_area_agent(argc, argv, role);
}

}  // namespace covernet::process
