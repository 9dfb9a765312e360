#include "area/area_simulation.hpp"

#include <chrono>
#include <memory>

#include "area/area_mission.hpp"
#include "area/area_sim_dashboard.hpp"
#include "area/ground_station_agent.hpp"
#include "core/dtn/report_log.hpp"
#include "core/mission/run_end.hpp"
#include "core/mission/simulated_agents.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core {

SimulationResult simulate_area(const AreaScenario& scenario, const SimulationOptions& given) {
  const auto wall_start = std::chrono::steady_clock::now();
  const AreaMission mission(scenario);
  std::unique_ptr<ReportLog> report_log;  // outlives the station that writes it
  const GroundStationAgent* ground = nullptr;
  SimulationOptions options = given;
  if (given.progress) {  // the progress line shows the station's MSCR, as `run`'s does
    options.progress = [&given, &ground](RunProgress p) {
      if (ground != nullptr) p.mscr = ground->mscr().mscr();
      given.progress(p);
    };
  }
  const SimulatedAgents agents(mission.agents(), options, [&](const AgentSpec& spec, BundleStore& store) {
    if (spec.role != kGroundStationRole) return mission.make_agent(spec.id, store);
    if (options.store_dir)
      report_log = std::make_unique<ReportLog>(*options.store_dir / (spec.id + "-reports.db"));
    auto station = std::make_unique<GroundStationAgent>(mission.ground_station_config(), store,
                                                        mission.contacts(), report_log.get());
    ground = station.get();
    return std::unique_ptr<Agent>(std::move(station));
  });

  std::unique_ptr<AreaSimDashboard> dashboard;
  InProcessRunner::ObserveFn observe;
  if (options.event_log) {
    dashboard = std::make_unique<AreaSimDashboard>(mission, *options.event_log);
    dashboard->watch_station(*ground, ground->id());
    observe = [&dashboard](const std::string& agent, std::uint64_t step, const StepOutput& out) {
      dashboard->observe(agent, step, out);
    };
  }

  SimulationResult result;
  result.run = agents.run(scenario.dt, scenario.limit_step(), {}, observe);
  if (dashboard) dashboard->finish();
  result.timeline = ground->timeline();
  result.summary = summarize(result.run.counters, result.timeline);
  result.summary.scenario = scenario.name;
  stamp_run_end(result.summary, simulated_run_end(result.run, scenario.dt, wall_start));
  return result;
}

}  // namespace covernet::core
