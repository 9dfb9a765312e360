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
#include "in_process_area_run.hpp"

using namespace covernet::core;

namespace {

struct SimRun {
  RunResult result;
  MscrTimeline timeline{1};
  MissionSummary summary;
};

SimRun run_sim(const AreaScenario& scenario, bool skip_idle = true) {
  area_test::InProcessAreaRun in_process = area_test::run_area_in_process(scenario, skip_idle);
  SimRun run;
  run.result = std::move(in_process.result);
  run.timeline = std::move(in_process.timeline);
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

TEST(AreaMission, EndsWhenEveryReportIsInEvenIfTheGnNeverStopsMoving) {
  // A 1 m area: the patrolling GN starts a leg every step, and its telemetry
  // kept the mission running to time.limit (40,001 steps of a 20,000 s
  // limit, for reports that had all arrived by a few hundred seconds).
  AreaScenario s = small(SensingPolicy::bfs, ConnectionMode::mobile_intermittent);
  s.side = 1;
  s.depth = 2;
  s.sensing_time = 1.0;
  s.time_limit = 20000.0;
  const SimRun run = run_sim(s);
  EXPECT_FALSE(run.result.reached_limit);
  EXPECT_EQ(run.summary.delivered, run.summary.generated);
  EXPECT_DOUBLE_EQ(run.summary.final_mscr, 1.0);
  ASSERT_TRUE(run.summary.t_mscr_10.has_value());
  // It ends a few steps (the last custody acks) after the last report arrived.
  const double end = static_cast<double>(run.result.last_step) * s.dt;
  EXPECT_LE(end, *run.summary.t_mscr_10 + 10 * s.dt);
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

// gn.count > 1 (docs/model.md#several-gns): each SN reports to the GN of its
// part, each GN carries to the gateway, and the mission still ends with
// everything delivered exactly once.
TEST(AreaMission, SeveralGnsDeliverEveryReportOnceInEveryMode) {
  for (ConnectionMode mode : {ConnectionMode::full_fixed, ConnectionMode::mobile_intermittent,
                              ConnectionMode::fixed_intermittent}) {
    for (int gns : {2, 3, 16}) {
      AreaScenario s = small(SensingPolicy::xy_sweep, mode);
      s.split = 4;
      s.depth = 4;
      s.gn_count = gns;
      const SimRun skipping = run_sim(s, true);
      const std::string what = std::string(to_string(mode)) + ", " + std::to_string(gns) + " GNs";
      EXPECT_FALSE(skipping.result.reached_limit) << what;
      EXPECT_EQ(skipping.summary.generated, 1u << (2 * s.depth)) << what;  // one report per finest block
      EXPECT_EQ(skipping.summary.delivered, skipping.summary.generated) << what;
      // A copy retransmitted when the ack missed the contact is dropped, not counted.
      EXPECT_EQ(skipping.summary.rejected, 0u) << what;
      EXPECT_DOUBLE_EQ(skipping.summary.final_mscr, 1.0) << what;
      for (int g = 0; g < gns; ++g) {
        const std::string gn = gn_id(g);
        ASSERT_TRUE(skipping.result.counters.count(gn)) << what;
        EXPECT_GT(skipping.result.counters.at(gn).transmissions, 0u)
            << what << ": " << gn << " carried nothing";
      }
      EXPECT_EQ(skipping.timeline.to_csv(), run_sim(s, false).timeline.to_csv()) << what;
    }
  }
}

TEST(AreaMission, EachSnIsLinkedToTheGnOfItsPartOnly) {
  AreaScenario s = small(SensingPolicy::bfs, ConnectionMode::mobile_intermittent);
  s.split = 4;
  s.gn_count = 2;
  const AreaMission mission(s);
  std::vector<std::string> ids;
  for (const AgentSpec& a : mission.agents()) ids.push_back(a.id);
  EXPECT_EQ(ids.size(), 16u + 2u + 2u);
  EXPECT_EQ(ids[16], "gn0");
  EXPECT_EQ(ids[17], "gn1");
  const std::vector<AreaLink>& links = mission.links();
  ASSERT_EQ(links.size(), 16u + 2u + 1u);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(links[i].kind, "sn_gn");
    EXPECT_EQ(links[i].from, sn_id(i));
    EXPECT_EQ(links[i].to, i < 8 ? "gn0" : "gn1");
  }
  EXPECT_EQ(links[16].from, "gn0");
  EXPECT_EQ(links[17].from, "gn1");
  EXPECT_EQ(links[17].to, "gateway");
  EXPECT_EQ(links[18].kind, "gateway_ground");
}

TEST(AreaMission, GnCountOneIsThePaperMission) {
  AreaScenario s = small(SensingPolicy::eddy_sweep, ConnectionMode::mobile_intermittent);
  const std::string implicit = run_sim(s).timeline.to_csv();
  s.gn_count = 1;
  EXPECT_EQ(run_sim(s).timeline.to_csv(), implicit);
  EXPECT_EQ(AreaMission(s).links().size(), 4u + 1u + 1u);
}

TEST(AreaMission, SwarmScenariosDeliverEverythingAndRepeatExactly) {
  for (const char* name : {"area-swarm-16sn-2gn", "area-swarm-64sn-4gn"}) {
    const AreaScenario s = scenario_file(name);
    const SimRun run = run_sim(s);
    EXPECT_FALSE(run.result.reached_limit) << name;
    EXPECT_EQ(run.summary.generated, static_cast<std::uint64_t>(1u << (2 * s.depth))) << name;
    EXPECT_EQ(run.summary.delivered, run.summary.generated) << name;
    EXPECT_DOUBLE_EQ(run.summary.final_mscr, 1.0) << name;
    EXPECT_EQ(run_sim(s).timeline.to_csv(), run.timeline.to_csv()) << name;
  }
}
