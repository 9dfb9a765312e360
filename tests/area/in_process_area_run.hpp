#pragma once
// An area scenario's agents stepped in this process as `covernet sim` steps
// them, with optional extra agents beside them (a rogue publishing under
// other agents' names), for the mission-level tests.

#include <memory>
#include <vector>

#include "area/area_mission.hpp"
#include "area/ground_station_agent.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "core/lockstep/in_process_runner.hpp"
#include "core/mscr/mscr_timeline.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core::area_test {

struct InProcessAreaRun {
  RunResult result;
  MscrTimeline timeline{1};  // the ground station's
};

inline InProcessAreaRun run_area_in_process(const AreaScenario& scenario, bool skip_idle = true,
                                            const std::vector<Agent*>& extra = {}) {
  AreaMission mission(scenario);
  std::vector<std::unique_ptr<MemoryBundleStore>> stores;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<Agent*> raw;
  GroundStationAgent* gs = nullptr;
  for (const AgentSpec& spec : mission.agents()) {
    stores.push_back(std::make_unique<MemoryBundleStore>());
    agents.push_back(mission.make_agent(spec.id, *stores.back()));
    raw.push_back(agents.back().get());
    if (spec.role == kGroundStationRole) gs = dynamic_cast<GroundStationAgent*>(agents.back().get());
  }
  raw.insert(raw.end(), extra.begin(), extra.end());
  InProcessRunner runner(raw, scenario.dt, scenario.limit_step(), skip_idle);
  InProcessAreaRun run;
  run.result = runner.run();
  run.timeline = gs->timeline();
  return run;
}

}  // namespace covernet::core::area_test
