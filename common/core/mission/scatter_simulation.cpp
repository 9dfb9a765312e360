#include "core/mission/scatter_simulation.hpp"

#include <chrono>
#include <memory>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "core/mission/scatter_mission.hpp"

namespace covernet::core {

ScatterSimulationResult simulate_scatter(const ScatterScenario& scenario, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ScatterMission mission(scenario);
  if (options.store_dir) std::filesystem::create_directories(*options.store_dir);

  std::vector<std::unique_ptr<BundleStore>> stores;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<Agent*> order;
  const ScatterPlannerAgent* planner = nullptr;
  for (const AgentSpec& spec : mission.agents()) {
    if (options.store_dir) {
      stores.push_back(std::make_unique<SqliteBundleStore>(*options.store_dir / (spec.id + ".db")));
    } else {
      stores.push_back(std::make_unique<MemoryBundleStore>());
    }
    agents.push_back(mission.make_agent(spec.id, *stores.back()));
    if (spec.role == "ground_station") planner = dynamic_cast<const ScatterPlannerAgent*>(agents.back().get());
    order.push_back(agents.back().get());
  }

  InProcessRunner runner(order, scenario.dt, scenario.limit_step(), options.skip_idle);
  ScatterSimulationResult result;
  result.run = runner.run(options.progress);
  result.drops = planner->drops();
  result.summary = summarize_scatter(scenario, result.run.counters, result.drops);
  result.summary.mode = "sim";
  result.summary.processes = 1;
  result.summary.sim_end = static_cast<double>(result.run.last_step) * scenario.dt;
  result.summary.steps_executed = result.run.steps_executed;
  result.summary.reached_time_limit = result.run.reached_limit;
  result.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace covernet::core
