// End-to-end behaviour of the area mission in one process (the `sim` path).
#include "area/area_mission.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "area/ground_station_agent.hpp"
#include "area/mission_summary.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "core/lockstep/in_process_runner.hpp"

using namespace covernet::core;

namespace {

struct SimRun {
  RunResult result;
  MscrTimeline timeline{1};
  MissionSummary summary;
};

SimRun run_sim(const AreaScenario& scenario, bool skip_idle = true) {
  AreaMission mission(scenario);
  std::vector<std::unique_ptr<MemoryBundleStore>> stores;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<Agent*> raw;
  GroundStationAgent* gs = nullptr;
  for (const AgentSpec& spec : mission.agents()) {
    stores.push_back(std::make_unique<MemoryBundleStore>());
    agents.push_back(mission.make_agent(spec.id, *stores.back()));
    raw.push_back(agents.back().get());
    if (spec.role == "ground_station") gs = dynamic_cast<GroundStationAgent*>(agents.back().get());
  }
  InProcessRunner runner(raw, scenario.dt, scenario.limit_step(), skip_idle);
  SimRun run;
  run.result = runner.run();
  run.timeline = gs->timeline();
  run.summary = summarize(run.result.counters, run.timeline);
  return run;
}

AreaScenario scenario_file(const std::string& name) {
  return load_area_scenario_file(std::string(COVERNET_SOURCE_DIR) + "/deploy/scenarios/" + name + ".yaml");
}

AreaScenario small(SensingPolicy policy, ConnectionMode mode) {
  AreaScenario s;
  s.side = 256;
  s.depth = 3;
  s.split = 2;
  s.policy = policy;
  s.mode = mode;
  // Keep the paper's geometry ratios: ranges scale with the side.
  s.sn_gn.range = default_range(mode) / 4.0;
  return s;
}

}  // namespace

TEST(AreaMission, FullFixedDeliversEveryReportOnce) {
  const SimRun run = run_sim(scenario_file("area-xy-full"));
  EXPECT_EQ(run.summary.generated, 4u * 256u);
  EXPECT_EQ(run.summary.delivered, 4u * 256u);
  EXPECT_EQ(run.summary.duplicates_dropped, 0u);
  EXPECT_DOUBLE_EQ(run.summary.final_mscr, 1.0);
  EXPECT_FALSE(run.result.reached_limit);
}

TEST(AreaMission, SkippingIdleStepsChangesNothing) {
  for (ConnectionMode mode : {ConnectionMode::full_fixed, ConnectionMode::mobile_intermittent,
                              ConnectionMode::fixed_intermittent}) {
    for (SensingPolicy policy : {SensingPolicy::xy_sweep, SensingPolicy::bfs}) {
      AreaScenario s = small(policy, mode);
      const SimRun skipping = run_sim(s, true);
      const SimRun every_step = run_sim(s, false);
      EXPECT_EQ(skipping.timeline.to_csv(), every_step.timeline.to_csv())
          << to_string(policy) << " " << to_string(mode);
      EXPECT_LT(skipping.result.steps_executed, every_step.result.steps_executed);
      EXPECT_EQ(skipping.summary.delivered, skipping.summary.generated);
    }
  }
}

TEST(AreaMission, LossyLinkStillDeliversEverythingExactlyOnce) {
  AreaScenario s = small(SensingPolicy::eddy_sweep, ConnectionMode::mobile_intermittent);
  s.sn_gn.loss = 0.3;
  s.gn_gateway.loss = 0.3;
  const SimRun run = run_sim(s);
  EXPECT_EQ(run.summary.delivered, run.summary.generated);
  EXPECT_GT(run.summary.lost_transmissions, 0u);
  EXPECT_GT(run.summary.retransmissions, 0u);
  EXPECT_DOUBLE_EQ(run.summary.final_mscr, 1.0);
}

TEST(AreaMission, SameSeedSameTimeline) {
  AreaScenario s = small(SensingPolicy::bfs, ConnectionMode::fixed_intermittent);
  s.sn_gn.loss = 0.2;
  EXPECT_EQ(run_sim(s).timeline.to_csv(), run_sim(s).timeline.to_csv());
}
