// ScatterDashboardFeed: the mission description (candidates, drones' homes),
// sparse telemetry and counters, one drop event per sensor; fed the drops of
// a real in-process scatter mission, the state holds every landing and the
// mission's cumulative delta.
#include <gtest/gtest.h>

#include "core/dashboard/dashboard_hub.hpp"
#include "scatter/scatter_dashboard_feed.hpp"
#include "scatter/scatter_mission.hpp"
#include "scatter/scatter_simulation.hpp"

using namespace covernet::core;
using nlohmann::json;

namespace {
ScatterScenario small_scenario() {
  return load_scatter_scenario_file(COVERNET_SOURCE_DIR
                                    "/tests/integration/scenarios/small-scatter-two-drones.yaml");
}
json state(DashboardHub& hub) {
  hub.flush();
  return json::parse(hub.state_json());
}
ScatterDrop drop(std::uint64_t sensor, double delta, double cumulative, double t) {
  ScatterDrop d;
  d.sensor = sensor;
  d.drone = "uav0";
  d.target_index = 4;
  d.target = {1, 1, 0};
  d.landed = {1.25, 0.75, 0};
  d.delta = delta;
  d.cumulative_delta = cumulative;
  d.t = t;
  return d;
}
}  // namespace

TEST(ScatterDashboardFeed, MissionEventHasTheCandidatesAndEveryDronesHome) {
  const ScatterMission mission(small_scenario());
  DashboardHub hub;
  ScatterDashboardFeed feed(mission, hub);
  feed.publish_mission();
  const json m = state(hub)["mission"];
  EXPECT_EQ(m["kind"], "scatter");
  EXPECT_EQ(m["method"], "smi");
  EXPECT_EQ(m["sensors"], 5);
  ASSERT_EQ(m["candidates"].size(), 9u);  // 3 x 3 grid, 1 m apart
  EXPECT_EQ(m["candidates"][8], json::array({2.0, 2.0}));
  ASSERT_EQ(m["agents"].size(), 3u);  // uav0, uav1, ground_station
  EXPECT_EQ(m["agents"][1]["id"], "uav1");
  EXPECT_EQ(m["agents"][1]["home"], json::array({2.0, -2.0}));
  EXPECT_FALSE(m["agents"][2].contains("home"));
}

TEST(ScatterDashboardFeed, DropEventCarriesTargetLandingAndDeltas) {
  const ScatterMission mission(small_scenario());
  DashboardHub hub;
  ScatterDashboardFeed feed(mission, hub);
  feed.on_drops({drop(0, 0.5, 0.5, 3.0), drop(1, 0.25, 0.75, 6.5)});
  const json s = state(hub);
  ASSERT_EQ(s["drops"].size(), 2u);
  const json& d = s["drops"][1];
  EXPECT_EQ(d["sensor"], 1);
  EXPECT_EQ(d["drone"], "uav0");
  EXPECT_EQ(d["target_index"], 4);
  EXPECT_EQ(d["target"], json::array({1.0, 1.0}));
  EXPECT_EQ(d["landed"], json::array({1.25, 0.75}));
  EXPECT_DOUBLE_EQ(d["delta"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(d["cumulative_delta"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(d["t"].get<double>(), 6.5);
  EXPECT_DOUBLE_EQ(s["t"].get<double>(), 6.5);
}

TEST(ScatterDashboardFeed, ASensorIsPublishedOnceEvenIfPassedAgain) {
  const ScatterMission mission(small_scenario());
  DashboardHub hub;
  ScatterDashboardFeed feed(mission, hub);
  feed.on_drops({drop(0, 0.5, 0.5, 3.0)});
  feed.on_drops({drop(0, 0.5, 0.5, 3.0), drop(1, 0.25, 0.75, 6.5)});  // a restarted station's record
  EXPECT_EQ(state(hub)["drops"].size(), 2u);
}

TEST(ScatterDashboardFeed, RepeatedTelemetryAndUnchangedCountersMakeNoEvents) {
  const ScatterMission mission(small_scenario());
  DashboardHub hub;
  ScatterDashboardFeed feed(mission, hub);
  const Telemetry out{"uav", MotionSegment{1.0, 3.0, Vec3{0, -2, 0}, Vec3{1, 1, 0}}, "to target"};
  feed.on_telemetry("uav0", out, 1.0);
  feed.on_telemetry("uav0", out, 1.0);
  AgentCounters c;
  c.generated = 1;
  feed.on_step_done("uav0", 6, c);
  feed.on_step_done("uav0", 7, c);
  const json s = state(hub);
  EXPECT_EQ(s["seq"], 2);
  EXPECT_EQ(s["agents"]["uav0"]["activity"], "to target");
  EXPECT_EQ(s["agents"]["uav0"]["segment"]["to"], json::array({1.0, 1.0, 0.0}));
  EXPECT_EQ(s["counters"]["uav0"]["generated"], 1);
  EXPECT_DOUBLE_EQ(s["t"].get<double>(), 6 * mission.scenario().dt);
}

TEST(ScatterDashboardFeed, AWholeMissionsDropsGiveItsCumulativeDelta) {
  const ScatterScenario scenario = small_scenario();
  const ScatterSimulationResult sim = simulate_scatter(scenario, SimulationOptions{});
  ASSERT_EQ(sim.drops.size(), 5u);
  const ScatterMission mission(scenario);
  DashboardHub hub;
  ScatterDashboardFeed feed(mission, hub);
  feed.publish_mission();
  feed.on_drops(sim.drops);
  feed.publish_end();
  const json s = state(hub);
  ASSERT_EQ(s["drops"].size(), 5u);
  EXPECT_TRUE(s["finished"].get<bool>());
  EXPECT_EQ(s["drops"].back()["cumulative_delta"].get<double>(), sim.summary.cumulative_delta);
  for (std::size_t i = 0; i < sim.drops.size(); ++i) {
    EXPECT_EQ(s["drops"][i]["landed"][0].get<double>(), sim.drops[i].landed.x);
    EXPECT_EQ(s["drops"][i]["landed"][1].get<double>(), sim.drops[i].landed.y);
  }
  EXPECT_DOUBLE_EQ(s["t"].get<double>(), sim.drops.back().t);
}
