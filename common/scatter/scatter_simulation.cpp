#include "scatter/scatter_simulation.hpp"

#include <chrono>

#include "core/mission/run_end.hpp"
#include "core/mission/simulated_agents.hpp"
#include "core/step/agent_roles.hpp"  // kGroundStationId
#include "scatter/scatter_mission.hpp"

namespace covernet::core {

ScatterSimulationResult simulate_scatter(const ScatterScenario& scenario, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ScatterMission mission(scenario);
  const SimulatedAgents agents(mission.agents(), options, [&](const AgentSpec& spec, BundleStore& store) {
    return mission.make_agent(spec.id, store);
  });

  ScatterSimulationResult result;
  result.run = agents.run(scenario.dt, scenario.limit_step());
  const auto& planner = dynamic_cast<const ScatterPlannerAgent&>(agents.agent(kGroundStationId));
  result.drops = planner.drops();
  result.summary = summarize_scatter(scenario, result.run.counters, result.drops);
  result.summary.replan = summarize_replan_latency(planner.replan_ms());
  stamp_run_end(result.summary, simulated_run_end(result.run, scenario.dt, wall_start));
  return result;
}

}  // namespace covernet::core
