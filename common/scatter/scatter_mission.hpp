#pragma once
// Turns a scatter scenario into its agents: one scatter drone per drone
// (uav0, uav1, ...) and the ground station running the planner. `covernet
// sim` builds all of them in one process; each process builds its own.

#include <memory>
#include <string>
#include <vector>

#include "core/dtn/bundle_store.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/step/agent.hpp"
#include "scatter/scatter_drone_agent.hpp"
#include "scatter/scatter_planner_agent.hpp"
#include "scatter/scatter_scenario.hpp"

namespace covernet::core {

class ScatterMission {
 public:
  explicit ScatterMission(ScatterScenario scenario);

  const ScatterScenario& scenario() const { return scenario_; }
  // Every agent, in a fixed order: the drones, then the ground station.
  const std::vector<AgentSpec>& agents() const { return agents_; }
  ScatterDroneConfig drone_config(int drone) const;
  ScatterPlannerConfig planner_config() const;
  // The store keeps the agent's state across restarts. Throws
  // std::invalid_argument for an id that is not in agents().
  std::unique_ptr<Agent> make_agent(const std::string& id, BundleStore& store) const;

 private:
  ScatterScenario scenario_;
  std::vector<AgentSpec> agents_;
};

}  // namespace covernet::core
