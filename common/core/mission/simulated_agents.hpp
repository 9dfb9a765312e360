#pragma once
// The agents of one in-process mission (`covernet sim`), in mission order,
// each with its own bundle store: SQLite files in the options' store_dir
// (so a simulation leaves the same stores a distributed run does), else
// memory. Shared by every mission kind's simulation.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/dtn/bundle_store.hpp"
#include "core/lockstep/in_process_runner.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/mission/simulation_options.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

class SimulatedAgents {
 public:
  using Factory = std::function<std::unique_ptr<Agent>(const AgentSpec&, BundleStore&)>;

  SimulatedAgents(const std::vector<AgentSpec>& specs, const SimulationOptions& options, const Factory& make);

  // The agent made for `id`; throws std::invalid_argument for an unknown id.
  Agent& agent(const std::string& id) const;

  // Runs the mission to its end or the limit step; `losses` (optional) names
  // the agents that die for good before a step (InProcessRunner::on_losses).
  RunResult run(double dt, std::uint64_t limit_step, const InProcessRunner::LossFn& losses = {},
                const InProcessRunner::ObserveFn& observe = {}) const;

 private:
  SimulationOptions options_;
  std::vector<std::string> ids_;
  std::vector<std::unique_ptr<BundleStore>> stores_;
  std::vector<std::unique_ptr<Agent>> agents_;
};

}  // namespace covernet::core
