// Ropeway missions in one process: the scenario file and its errors, the
// ground station's coverage equal to an offline evaluation of the cameras'
// schedules, idle skipping that changes nothing, and a camera killed for good
// whose merged points stay covered by the neighbours' changed schedules.
#include "ropeway/ropeway_mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/coverage/quota_coverage.hpp"
#include "core/scenario/scenario_error.hpp"
#include "ropeway/ropeway_output.hpp"
#include "ropeway/ropeway_simulation.hpp"
#include "scenario_error_from.hpp"

using namespace covernet::core;

namespace {

const std::string kMaps = COVERNET_SOURCE_DIR "/deploy/maps";

RopewayScenario parse(const std::string& text) {
  return load_ropeway_scenario(YamlReader::parse(text), kMaps);
}

std::string error_of(const std::string& text) {
  return scenario_error_from([&] { parse(text); }, text).what();
}

std::string scenario(const std::string& extra = "", double horizon = 120.0) {
  return "kind: ropeway\nplan:\n  map: map1-grid.csv\n  q: 0.75\ntime:\n  horizon: " +
         std::to_string(horizon) + "\n" + extra;
}

RopewaySimulationResult simulate(const RopewayScenario& s, bool skip_idle = true) {
  SimulationOptions options;
  options.skip_idle = skip_idle;
  return simulate_ropeway(s, options);
}

}  // namespace

TEST(RopewayScenario, PlansTheMapAndNamesItsAgents) {
  const RopewayScenario s = parse(scenario());
  EXPECT_EQ(s.points.size(), 98u);
  EXPECT_EQ(s.quotas, std::vector<double>(98, 0.5));
  EXPECT_EQ(s.method, "proposed");
  EXPECT_GT(s.camera_count(), 3u);
  const std::vector<std::string> ids = s.agent_ids();
  EXPECT_EQ(ids.front(), "cam0");
  EXPECT_EQ(ids[ids.size() - 2], "gateway");
  EXPECT_EQ(ids.back(), "ground_station");
  EXPECT_EQ(s.time_limit, 180.0);  // horizon + 60 s to drain
  EXPECT_NO_THROW(load_ropeway_scenario_file(COVERNET_SOURCE_DIR "/deploy/scenarios/ropeway-map1.yaml"));
}

TEST(RopewayScenario, BadInputNamesTheKey) {
  EXPECT_NE(error_of(scenario("cameras:\n  sped: 2\n")).find("sped"), std::string::npos);
  EXPECT_NE(error_of(scenario("cameras:\n  schedule: zigzag\n")).find("cameras.schedule"), std::string::npos);
  EXPECT_NE(error_of(scenario("cameras:\n  speed: -1\n")).find("cameras.speed"), std::string::npos);
  EXPECT_NE(error_of(scenario("coverage:\n  quotas: [0.5, 0.5]\n")).find("one quota per monitoring point"),
            std::string::npos);
  EXPECT_NE(error_of(scenario("coverage:\n  quota: 1.5\n")).find("coverage.quota"), std::string::npos);
  EXPECT_NE(error_of("kind: ropeway\nplan:\n  map: nowhere.csv\n").find("plan.map"), std::string::npos);
  EXPECT_NE(error_of("kind: ropeway\nplan:\n  map: map1-grid.csv\n  q: 2\n").find("plan.q"),
            std::string::npos);
  EXPECT_NE(
      error_of(scenario("faults:\n  - {action: kill, target: ground_station, at: 5, restart_after: 1}\n"))
          .find("ground station cannot be killed"),
      std::string::npos);
  // Only a camera may stay dead; the gateway must come back.
  EXPECT_NE(error_of(scenario("faults:\n  - {action: kill, target: gateway, at: 5}\n")).find("restart_after"),
            std::string::npos);
  EXPECT_NO_THROW(parse(scenario("faults:\n  - {action: kill, target: cam1, at: 5}\n")));
  EXPECT_TRUE(parse(scenario("faults:\n  - {action: kill, target: cam1, at: 5}\n")).faults.at(0).permanent());
}

TEST(RopewayMission, StationCoverageEqualsTheSchedulesEvaluatedOffline) {
  const RopewayScenario s = parse(scenario("cameras:\n  schedule: dwell\n  dwell: 6\n"));
  const RopewaySimulationResult r = simulate(s);
  EXPECT_FALSE(r.run.reached_limit);
  // Offline: every camera's legs over [0, T], straight from its schedule.
  const RopewayMission mission(s);
  QuotaCoverage offline(s.points, s.quotas);
  std::uint64_t legs = 0;
  for (std::size_t e = 0; e < s.camera_count(); ++e) {
    const RopeCameraConfig c = mission.camera_config(e);
    const RopeSchedule schedule(c.ends, c.speed, c.dwell);
    for (RopeLeg leg = schedule.first(); leg.motion.t_begin < s.horizon; leg = schedule.after(leg)) {
      MotionSegment m = leg.motion;
      if (m.t_end > s.horizon) {
        m.to = m.position_at(s.horizon);
        m.t_end = s.horizon;
      }
      if (m.t_end > m.t_begin) {
        offline.add(m, c.range);
        ++legs;
      }
    }
  }
  EXPECT_EQ(r.coverage.at("observations").get<std::uint64_t>(), legs);
  const std::vector<double> expected = offline.ratios(0.0, s.horizon);
  const nlohmann::json& points = r.coverage.at("points");
  ASSERT_EQ(points.size(), expected.size());
  int positive = 0;
  for (std::size_t u = 0; u < expected.size(); ++u) {
    EXPECT_NEAR(points[u].at("coverage").get<double>(), expected[u], 1e-12) << "point " << u;
    positive += expected[u] > 0.0;
  }
  EXPECT_EQ(positive, 98);
  EXPECT_NEAR(r.coverage.at("scores").at("H1").get<double>(), offline.scores(expected).h1_mean, 1e-12);
  // The lower-case names of earlier releases are still written, deprecated, with the same values.
  for (int i = 1; i <= 5; ++i) {
    const std::string n = std::to_string(i);
    EXPECT_EQ(r.coverage.at("scores").at("h" + n), r.coverage.at("scores").at("H" + n)) << "h" << n;
  }
  // Rows rise to the final H1 (coverage over [0, t] known at t).
  ASSERT_FALSE(r.rows.empty());
  EXPECT_GT(r.rows.back().t, s.horizon - 1e-9);
  EXPECT_NEAR(r.rows.back().scores.h1_mean, offline.scores(expected).h1_mean, 1e-12);
}

TEST(RopewayMission, SkippingIdleStepsChangesNothing) {
  const RopewayScenario s = parse(scenario("faults:\n  - {action: kill, target: cam2, at: 33}\n", 60.0));
  const RopewaySimulationResult skip = simulate(s, true);
  const RopewaySimulationResult every = simulate(s, false);
  EXPECT_EQ(skip.coverage, every.coverage);
  ASSERT_EQ(skip.rows.size(), every.rows.size());
  for (std::size_t i = 0; i < skip.rows.size(); ++i)
    EXPECT_EQ(coverage_csv_row(skip.rows[i]), coverage_csv_row(every.rows[i]));
  EXPECT_LT(skip.run.steps_executed, every.run.steps_executed);
}

TEST(RopewayMission, AKilledCamerasPointsStayCoveredByItsNeighbours) {
  const std::string kill = "faults:\n  - {action: kill, target: cam3, at: 40}\n";
  const RopewayScenario s = parse(scenario("cameras:\n  recovery_dwell: 25\n" + kill, 200.0));
  const RopewaySimulationResult r = simulate(s);
  const nlohmann::json& f = r.coverage.at("failure");
  EXPECT_EQ(f.at("camera"), "cam3");
  EXPECT_EQ(f.at("t").get<double>(), 40.0);
  ASSERT_EQ(r.coverage.at("lost").size(), 1u);
  // The neighbours' re-plan reaches the station: a guarding report after the
  // loss, within the horizon (one step's delivery at the least).
  const double guard_latency = r.coverage.at("lost")[0].at("guard_latency_s").get<double>();
  EXPECT_TRUE(std::isfinite(guard_latency));
  EXPECT_GT(guard_latency, 0.0);
  EXPECT_LT(guard_latency, 200.0 - 40.0);
  const std::vector<std::size_t> watched = points_watched_by(s, "cam3");
  ASSERT_FALSE(watched.empty());
  ASSERT_EQ(f.at("after").at("dead_camera_points").size(), watched.size());
  for (const nlohmann::json& p : f.at("after").at("dead_camera_points")) {
    EXPECT_GT(p.at("coverage").get<double>(), 0.0) << "point " << p.at("point");
  }
  EXPECT_GT(f.at("before").at("dead_camera_points_min").get<double>(), 0.0);

  // Without the neighbours' change of schedule those points get less.
  const RopewayScenario passive = parse(scenario("cameras:\n  recovery_dwell: 0\n" + kill, 200.0));
  const RopewaySimulationResult p = simulate(passive);
  double with = 0.0;
  double without = 0.0;
  for (std::size_t i = 0; i < watched.size(); ++i) {
    with += f.at("after").at("dead_camera_points")[i].at("coverage").get<double>();
    without += p.coverage.at("failure").at("after").at("dead_camera_points")[i].at("coverage").get<double>();
  }
  EXPECT_GT(with, without);
}
