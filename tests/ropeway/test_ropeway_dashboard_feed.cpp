// RopewayDashboardFeed: the mission description (points with quotas, merged
// points, ropes and their cameras), one coverage event per station row, the
// points' C_u with new rows, each camera loss once, the cameras' motion once
// however it arrives; fed a real in-process ropeway mission with a killed
// camera, the state's H1..H5, C_u and loss equal coverage.json.
#include <gtest/gtest.h>

#include "core/dashboard/dashboard_hub.hpp"
#include "ropeway/ropeway_dashboard_feed.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_simulation.hpp"

using namespace covernet::core;
using nlohmann::json;

namespace {
RopewayScenario scenario(const char* name = "small-ropeway.yaml") {
  return load_ropeway_scenario_file(std::string(COVERNET_SOURCE_DIR "/tests/integration/scenarios/") + name);
}
json state(DashboardHub& hub) {
  hub.flush();
  return json::parse(hub.state_json());
}
CoverageRow row(double t, double h1, std::uint64_t observations) {
  CoverageRow r;
  r.t = t;
  r.scores.h1_mean = h1;
  r.scores.h2_quota_achieved = h1 / 2;
  r.scores.h5_quota_shortfall = 1 - h1;
  r.observations = observations;
  return r;
}
// A station state with `rows` so far and C_u = `c` for every point.
RopewayState station_state(const RopewayScenario& s, const std::vector<CoverageRow>& rows, double t,
                           double c) {
  RopewayState st;
  st.t = t;
  st.coverage.assign(s.points.size(), c);
  st.quotas = &s.quotas;
  st.rows = &rows;
  st.observations = rows.empty() ? 0 : rows.back().observations;
  return st;
}

class RopewayDashboardFeedTest : public ::testing::Test {
 protected:
  const RopewayScenario s = scenario();
  const RopewayMission mission{s};
  DashboardHub hub;
  RopewayDashboardFeed feed{mission, hub};
};
}  // namespace

TEST_F(RopewayDashboardFeedTest, MissionEventHasPointsQuotasMergedPointsAndRopes) {
  feed.publish_mission();
  const json m = state(hub)["mission"];
  EXPECT_EQ(m["kind"], "ropeway");
  EXPECT_EQ(m["name"], "small-ropeway");
  EXPECT_EQ(m["schedule"], "patrol");
  EXPECT_DOUBLE_EQ(m["horizon"].get<double>(), 60.0);
  ASSERT_EQ(m["points"].size(), s.points.size());
  EXPECT_EQ(m["points"][1], json::array({5.0, 0.0, 0.0}));
  EXPECT_EQ(m["quotas"].size(), s.points.size());
  ASSERT_EQ(m["merged"].size(), s.plan.merged_points.size());
  ASSERT_EQ(m["ropes"].size(), s.camera_count());
  EXPECT_EQ(m["ropes"][2]["camera"], "cam2");
  EXPECT_EQ(m["ropes"][2]["a"], s.plan.ropes[2].a);
  EXPECT_EQ(m["ropes"][2]["b"], s.plan.ropes[2].b);
  ASSERT_EQ(m["agents"].size(), s.camera_count() + 2);  // the cameras, gateway, ground station
  EXPECT_EQ(m["agents"][1]["rope"], 1);
  EXPECT_FALSE(m["agents"].back().contains("rope"));
}

TEST_F(RopewayDashboardFeedTest, EachRowIsOneCoverageEventAndCuGoesWithNewRows) {
  std::vector<CoverageRow> rows{row(2.0, 0.25, 3)};
  feed.on_station(station_state(s, rows, 2.0, 0.25));
  rows.push_back(row(3.5, 0.5, 7));
  rows.push_back(row(4.0, 0.75, 9));
  feed.on_station(station_state(s, rows, 4.0, 0.75));
  const json j = state(hub);
  ASSERT_EQ(j["coverage_history"].size(), 3u);
  EXPECT_EQ(j["coverage_history"][1], json::array({3.5, 0.5, 0.25, 0.0, 0.0, 0.5}));
  EXPECT_DOUBLE_EQ(j["coverage"]["t"].get<double>(), 4.0);
  EXPECT_EQ(j["coverage"]["observations"], 9);
  EXPECT_DOUBLE_EQ(j["coverage"]["h"][0].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["point_coverage"]["t"].get<double>(), 4.0);
  ASSERT_EQ(j["point_coverage"]["c"].size(), s.points.size());
  EXPECT_DOUBLE_EQ(j["point_coverage"]["c"][0].get<double>(), 0.75);
  EXPECT_EQ(j["seq"], 5);  // three rows, C_u twice
}

TEST_F(RopewayDashboardFeedTest, NothingNewMakesNoEventsAndALossIsPublishedOnce) {
  const std::vector<CoverageRow> rows{row(2.0, 0.25, 3)};
  RopewayState st = station_state(s, rows, 2.0, 0.25);
  feed.on_station(st);
  feed.on_station(st);
  EXPECT_EQ(state(hub)["seq"], 2);
  st.lost.push_back({"cam1", 5.5});
  st.t = 5.5;
  feed.on_station(st);
  feed.on_station(st);
  const json j = state(hub);
  EXPECT_EQ(j["seq"], 3);
  ASSERT_EQ(j["lost"].size(), 1u);
  EXPECT_EQ(j["lost"][0]["camera"], "cam1");
  EXPECT_DOUBLE_EQ(j["lost"][0]["t"].get<double>(), 5.5);
}

TEST_F(RopewayDashboardFeedTest, ACamerasMotionIsOneEventFromTheStationOrTheMonitor) {
  const Telemetry leg{kRopeCameraRole, MotionSegment{0.0, 5.0, Vec3{0, 0, 0}, Vec3{5, 0, 0}}, "patrol"};
  const std::vector<CoverageRow> rows;
  RopewayState st = station_state(s, rows, 0.5, 0.0);
  st.cameras["cam0"] = leg;
  feed.on_telemetry("cam0", leg, 0.0);  // the monitor saw it first
  feed.on_station(st);
  const json j = state(hub);
  EXPECT_EQ(j["seq"], 1);
  EXPECT_EQ(j["agents"]["cam0"]["activity"], "patrol");
  EXPECT_EQ(j["agents"]["cam0"]["segment"]["to"], json::array({5.0, 0.0, 0.0}));
}

TEST_F(RopewayDashboardFeedTest, AFinalStateBeyondTheLastRowIsOneMoreCoverageEvent) {
  const std::vector<CoverageRow> rows{row(2.0, 0.25, 3)};
  feed.on_station(station_state(s, rows, 2.0, 0.25));
  feed.on_final_state(station_state(s, rows, 60.0, 0.5));
  feed.on_final_state(station_state(s, rows, 60.0, 0.5));
  feed.publish_end();
  const json j = state(hub);
  ASSERT_EQ(j["coverage_history"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["coverage"]["t"].get<double>(), 60.0);
  const CoverageScores expect =
      evaluate_coverage_functions(std::vector<double>(s.points.size(), 0.5), s.quotas);
  EXPECT_DOUBLE_EQ(j["coverage"]["h"][0].get<double>(), expect.h1_mean);
  EXPECT_DOUBLE_EQ(j["coverage"]["h"][4].get<double>(), expect.h5_quota_shortfall);
  EXPECT_DOUBLE_EQ(j["point_coverage"]["c"][3].get<double>(), 0.5);
  EXPECT_TRUE(j["finished"].get<bool>());
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 60.0);
}

// Not the fixture: a mission of its own, simulated in-process.
TEST(RopewayDashboardFeedRun, AWholeMissionWithAKilledCameraEndsAtCoverageJson) {
  const RopewayScenario s = scenario("small-ropeway-kill.yaml");
  const RopewaySimulationResult sim = simulate_ropeway(s, SimulationOptions{});
  const json& cov = sim.coverage;
  ASSERT_EQ(cov["lost"].size(), 1u);
  const RopewayMission mission(s);
  DashboardHub hub;
  RopewayDashboardFeed feed(mission, hub);
  feed.publish_mission();
  RopewayState st;
  st.t = s.horizon;
  for (const json& p : cov["points"]) st.coverage.push_back(p["coverage"].get<double>());
  st.quotas = &s.quotas;
  st.rows = &sim.rows;
  st.observations = cov["observations"].get<std::uint64_t>();
  for (const json& l : cov["lost"]) st.lost.push_back({l["camera"].get<std::string>(), l["t"].get<double>()});
  feed.on_final_state(st);
  feed.publish_end();
  const json j = state(hub);
  ASSERT_GE(j["coverage_history"].size(), sim.rows.size());
  const char* keys[] = {"H1", "H2", "H3", "H4", "H5"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(j["coverage"]["h"][i].get<double>(), cov["scores"][keys[i]].get<double>()) << keys[i];
  }
  EXPECT_EQ(j["coverage"]["observations"], cov["observations"]);
  for (std::size_t u = 0; u < s.points.size(); ++u) {
    EXPECT_EQ(j["point_coverage"]["c"][u].get<double>(), cov["points"][u]["coverage"].get<double>());
  }
  ASSERT_EQ(j["lost"].size(), 1u);
  EXPECT_EQ(j["lost"][0]["camera"], cov["lost"][0]["camera"]);
}
