#pragma once
// The agents of one in-process mission (`covernet sim`), in mission order,
// each with its own bundle store: SQLite files in the options' store_dir
// (so a simulation leaves the same stores a distributed run does), else
// memory. Shared by every mission kind's simulation.

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/agents/agent.hpp"
#include "core/dtn/bundle_store.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/mission/in_process_runner.hpp"
#include "core/mission/simulation_options.hpp"

namespace covernet::core {

class SimulatedAgents {
 public:
  using Factory = std::function<std::unique_ptr<Agent>(const AgentSpec&, BundleStore&)>;

  SimulatedAgents(const std::vector<AgentSpec>& specs, const SimulationOptions& options, const Factory& make);

  // The agent made for `id`; throws std::invalid_argument for an unknown id.
  Agent& agent(const std::string& id) const;

  // Runs the mission to its end or the limit step.
  RunResult run(double dt, std::uint64_t limit_step) const;

 private:
  SimulationOptions options_;
  std::vector<std::string> ids_;
  std::vector<std::unique_ptr<BundleStore>> stores_;
  std::vector<std::unique_ptr<Agent>> agents_;
};

// Fills the fields every kind's summary shares from how the run went.
template <class Summary>
void stamp_simulation_run(Summary& summary, const RunResult& run, double dt,
                          std::chrono::steady_clock::time_point wall_start) {
  summary.mode = "sim";
  summary.processes = 1;
  summary.sim_end = static_cast<double>(run.last_step) * dt;
  summary.steps_executed = run.steps_executed;
  summary.reached_time_limit = run.reached_limit;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

}  // namespace covernet::core
