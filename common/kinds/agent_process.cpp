#include "kinds/agent_process.hpp"

#include <spdlog/spdlog.h>

#include "core/scenario/scenario_error.hpp"
#include "kinds/mission_kind_registry.hpp"
#include "process/agent_process_options.hpp"
#include "process/hosted_agent.hpp"
#include "process/stop_signal.hpp"

namespace covernet::process {

int run_agent_process(int argc, char** argv, const char* role) {
  AgentProcessOptions options;
  if (const std::optional<int> exit_now = parse_agent_process_options(argc, argv, role, options))
    return *exit_now;
  spdlog::set_pattern("[%H:%M:%S.%e] [%l] %v");
  const std::atomic<bool>& stop = install_stop_signal();
  try {
    mission_kind_of_file(options.scenario_path).run_agent(options, stop);
    return 0;
  } catch (const core::ScenarioError& e) {
    spdlog::error("{}", e.located(options.scenario_path));
    return 2;
  } catch (const WrongAgentError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", options.id, e.what());
    return 1;
  }
}

}  // namespace covernet::process
