#include "kinds/agent_process.hpp"

#include <spdlog/spdlog.h>

#include "core/dtn/store_seal.hpp"
#include "core/scenario/scenario_error.hpp"
#include "kinds/mission_kind_registry.hpp"
#include "process/agent_process_options.hpp"
#include "process/clock_keys.hpp"
#include "process/hosted_agent.hpp"
#include "process/launcher_death.hpp"
#include "process/stop_signal.hpp"

namespace covernet::process {

namespace {

// An exit code if the process must not start: its launcher has already
// ended (1), or $COVERNET_LAUNCHER_PID is not a pid (2).
std::optional<int> die_with_launcher_or_exit(const std::string& id) {
  try {
    if (die_with_launcher()) return std::nullopt;
    spdlog::error("{}: the covernet run that started it has already ended; not joining", id);
    return 1;
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}: {}", id, e.what());
    return 2;
  }
}

}  // namespace

int run_agent_process(int argc, char** argv, const char* role) {
  AgentProcessOptions options;
  if (const std::optional<int> exit_now = parse_agent_process_options(argc, argv, role, options))
    return *exit_now;
  spdlog::set_pattern("[%H:%M:%S.%e] [%l] %v");
  const std::atomic<bool>& stop = install_stop_signal();
  if (const std::optional<int> exit_now = die_with_launcher_or_exit(options.id)) return *exit_now;
  try {
    mission_kind_of_file(options.scenario_path).run_agent(options, stop);
    return 0;
  } catch (const core::ScenarioError& e) {
    spdlog::error("{}", e.located(options.scenario_path));
    return 2;
  } catch (const WrongAgentError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const ClockKeyError& e) {
    spdlog::error("{}: {}", options.id, e.what());
    return 2;
  } catch (const core::DamagedStoreError& e) {
    // Its own exit code: the launcher must not restart it into the same loss.
    spdlog::error("{}: store damaged: {}", options.id, e.what());
    return core::kExitDamagedStore;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", options.id, e.what());
    return 1;
  }
}

}  // namespace covernet::process
