#include "core/mission/area_simulation.hpp"

#include <chrono>
#include <memory>
#include <vector>

#include "core/mission/area_mission.hpp"
#include "core/agents/ground_station_agent.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/report_log.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"

namespace covernet::core {

SimulationResult simulate_area(const AreaScenario& scenario, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  AreaMission mission(scenario);
  if (options.store_dir) std::filesystem::create_directories(*options.store_dir);

  std::vector<std::unique_ptr<BundleStore>> stores;
  std::unique_ptr<ReportLog> report_log;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<Agent*> order;
  const GroundStationAgent* ground = nullptr;
  for (const AgentSpec& spec : mission.agents()) {
    if (options.store_dir) {
      stores.push_back(std::make_unique<SqliteBundleStore>(*options.store_dir / (spec.id + ".db")));
    } else {
      stores.push_back(std::make_unique<MemoryBundleStore>());
    }
    if (spec.role == "ground_station") {
      if (options.store_dir) {
        report_log = std::make_unique<ReportLog>(*options.store_dir / (spec.id + "-reports.db"));
      }
      GroundStationConfig config = mission.ground_station_config();
      auto gs = std::make_unique<GroundStationAgent>(std::move(config), *stores.back(),
                                                     mission.contacts(), report_log.get());
      ground = gs.get();
      agents.push_back(std::move(gs));
    } else {
      agents.push_back(mission.make_agent(spec.id, *stores.back()));
    }
    order.push_back(agents.back().get());
  }

  InProcessRunner runner(order, scenario.dt, scenario.limit_step(), options.skip_idle);
  SimulationResult result;
  result.run = runner.run(options.progress);
  result.timeline = ground->timeline();
  result.summary = summarize(result.run.counters, result.timeline);
  result.summary.scenario = scenario.name;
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
