#include "ropeway/ropeway_simulation.hpp"

#include "core/mission/fault_schedule.hpp"
#include "core/mission/simulated_agents.hpp"
#include "core/step/agent_roles.hpp"  // kGroundStationId
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_output.hpp"

namespace covernet::core {

RopewaySimulationResult simulate_ropeway(const RopewayScenario& scenario, const SimulationOptions& options) {
  const RopewayMission mission(scenario);
  const SimulatedAgents agents(mission.agents(), options, [&](const AgentSpec& spec, BundleStore& store) {
    return mission.make_agent(spec.id, store);
  });

  // Only kills for good matter here: a restarted process changes no result.
  std::vector<Fault> permanent;
  for (const Fault& f : scenario.faults) {
    if (f.permanent()) permanent.push_back(f);
  }
  FaultSchedule faults(permanent, scenario.dt);
  RopewaySimulationResult result;
  result.run = agents.run(scenario.dt, scenario.limit_step(), [&](std::uint64_t step) {
    std::vector<std::string> lost;
    for (const FaultStep& f : faults.due(step, {})) {
      if (f.event == FaultEvent::kill) lost.push_back(f.target);
    }
    return lost;
  });
  const auto& station = dynamic_cast<const RopewayStationAgent&>(agents.agent(kGroundStationId));
  result.rows = station.rows();
  result.coverage = coverage_json(scenario, station);
  return result;
}

}  // namespace covernet::core
