// AreaDashboardFeed: the mission description, sparse telemetry and counters,
// first-sensed blocks, and links derived from the segments with the
// scenario's ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "area/area_dashboard_feed.hpp"
#include "area/area_mission.hpp"
#include "core/dashboard/dashboard_hub.hpp"

using namespace covernet::core;
using nlohmann::json;

namespace {
AreaMission small_mission() {
  return AreaMission(
      load_area_scenario_file(COVERNET_SOURCE_DIR "/tests/integration/scenarios/small-bfs-mobile.yaml"));
}
Telemetry hover(const std::string& role, double x, double y) {
  return Telemetry{role, MotionSegment{0.0, 1e9, Vec3{x, y, 0}, Vec3{x, y, 0}}, "hover"};
}
json state(DashboardHub& hub) {
  hub.flush();
  return json::parse(hub.state_json());
}
}  // namespace

TEST(AreaDashboardFeed, MissionEventNamesEveryAgentAndLink) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  feed.publish_mission();
  const json m = state(hub)["mission"];
  EXPECT_EQ(m["kind"], "area");
  EXPECT_EQ(m["side"], 256.0);
  EXPECT_EQ(m["depth"], 3);
  EXPECT_EQ(m["agents"].size(), mission.agents().size());
  EXPECT_EQ(m["links"].size(), 4u + 2u);  // sn0..sn3-gn0, gn0-gateway, gateway-ground_station
  EXPECT_EQ(m["links"][0]["range"], 90.5);
  EXPECT_TRUE(m["links"][4]["range"].is_null());  // no range: up unless in an outage
}

TEST(AreaDashboardFeed, WithSeveralGnsEverySnLinksToItsOwnGn) {
  AreaScenario s =
      load_area_scenario_file(COVERNET_SOURCE_DIR "/tests/integration/scenarios/small-bfs-mobile.yaml");
  s.gn_count = 2;
  const AreaMission mission(s);
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  feed.publish_mission();
  const json m = state(hub)["mission"];
  ASSERT_EQ(m["links"].size(), 4u + 2u + 1u);
  EXPECT_EQ(m["links"][1]["b"], "gn0");
  EXPECT_EQ(m["links"][2]["b"], "gn1");
  EXPECT_EQ(m["links"][5]["a"], "gn1");
  EXPECT_EQ(m["links"][5]["b"], "gateway");
  int gns = 0;
  for (const json& a : m["agents"]) gns += a["role"] == "gn" ? 1 : 0;
  EXPECT_EQ(gns, 2);
}

TEST(AreaDashboardFeed, LinkGoesUpAndDownWithDistanceAgainstTheRange) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  feed.on_telemetry("gn0", hover("gn", 64, 64), 0.0);
  feed.on_telemetry("sn0", hover("sn", 100, 64), 0.0);  // 36 m < 90.5 m
  EXPECT_EQ(state(hub)["links"]["sn0|gn0"]["up"], true);
  feed.on_telemetry("sn0", hover("sn", 250, 250), 2.0);  // far away
  const json s = state(hub);
  EXPECT_EQ(s["links"]["sn0|gn0"]["up"], false);
  EXPECT_EQ(s["links"]["gn0|gateway"]["up"], true);
  EXPECT_FALSE(s["links"].contains("sn1|gn0"));  // sn1 not placed yet: unknown, not down
}

TEST(AreaDashboardFeed, RepeatedTelemetryAndUnchangedCountersMakeNoEvents) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  feed.on_telemetry("gn0", hover("gn", 64, 64), 0.0);
  const auto after_first = state(hub)["seq"].get<std::uint64_t>();
  feed.on_telemetry("gn0", hover("gn", 64, 64), 0.0);  // the GN sends its segment to every SN
  AgentCounters c;
  c.generated = 3;
  feed.on_step_done("sn0", 4, c);
  const auto after_counters = state(hub)["seq"].get<std::uint64_t>();
  EXPECT_EQ(after_counters, after_first + 1);
  feed.on_step_done("sn0", 5, c);
  const json s = state(hub);
  EXPECT_EQ(s["seq"].get<std::uint64_t>(), after_counters);
  EXPECT_EQ(s["counters"]["sn0"]["generated"], 3);
  EXPECT_DOUBLE_EQ(s["t"].get<double>(), 4 * mission.scenario().dt);
}

TEST(AreaDashboardFeed, EachFinestBlockIsReportedOnceWhenFirstSensed) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  // depth 3 over 256 m: 32 m blocks.
  std::vector<LoggedReport> reports = {
      {{"sn0", 1}, {{10, 10, 0}, 5.0}, 6.0},
      {{"sn0", 2}, {{20, 20, 0}, 7.0}, 8.0},   // same block
      {{"sn1", 1}, {{40, 10, 0}, 9.0}, 10.0},  // next column
  };
  feed.on_reports(reports);
  feed.publish_end();
  const json s = state(hub);
  EXPECT_EQ(s["blocks"], json::parse("[[0,0,6.0],[1,0,10.0]]"));
  EXPECT_TRUE(s["finished"].get<bool>());
  EXPECT_DOUBLE_EQ(s["t"].get<double>(), 10.0);
}

TEST(AreaDashboardFeed, MscrRowsBecomeTheHistory) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  feed.on_mscr_rows({MscrRow{5.0, 0.1, {0.25, 0.1, 0.05}, 1}, MscrRow{9.0, 0.2, {0.5, 0.2, 0.1}, 2}});
  const json s = state(hub);
  EXPECT_EQ(s["mscr_history"].size(), 2u);
  EXPECT_DOUBLE_EQ(s["mscr"]["mscr"].get<double>(), 0.2);
  EXPECT_EQ(s["mscr"]["delivered"], 2);
}

TEST(AreaDashboardFeed, LinkQualityEventsCarryEachLinksFiguresAndBuildTheirHistory) {
  const AreaMission mission = small_mission();
  DashboardHub hub;
  AreaDashboardFeed feed(mission, hub);
  Bundle b;
  b.id = {"sn0", 1};
  b.created = 1.0;
  feed.on_hop(Envelope{"sn0", "gn0", 1, 2.0, BundleTransfer{b}});
  feed.on_hop(Envelope{"gn0", "sn0", 1, 4.0, CustodyAck{{b.id}}});
  AgentCounters c;
  c.transmissions = 1;
  c.peak_held = 1;
  feed.on_step_done("sn0", 8, c);  // 4 s: due
  feed.on_link_packets({{"sn_gn", "sn0", "gn0", 40, 10}});
  feed.publish_end();  // publishes what changed since
  const json s = state(hub);
  const json q = s["link_quality"]["sn0|gn0"];
  EXPECT_EQ(q["link"], "sn_gn");
  EXPECT_EQ(q["bundles_sent"], 1);
  EXPECT_EQ(q["peak_held"], 1);
  EXPECT_DOUBLE_EQ(q["delay_p50"].get<double>(), 3.0);  // created at 1, the GN's custody at 4
  EXPECT_EQ(q["packets_dropped"], 10);
  EXPECT_DOUBLE_EQ(q["packet_loss"].get<double>(), 0.25);
  const json h = s["link_quality_history"]["sn0|gn0"];
  ASSERT_EQ(h.size(), 2u);  // once with the step, once before the end with the packets
  EXPECT_TRUE(h[0][1].is_null());
  EXPECT_DOUBLE_EQ(h[1][1].get<double>(), 0.25);
  EXPECT_EQ(feed.link_quality().size(), mission.agents().size() - 1);  // every agent but the station sends
}
