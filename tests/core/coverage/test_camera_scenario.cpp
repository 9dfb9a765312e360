#include "core/coverage/camera_scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/scenario/scenario_error.hpp"
#include "scenario_error_from.hpp"

using covernet::core::CameraScenario;
using covernet::core::evaluate_camera_scenario;
using covernet::core::parse_camera_scenario;
using covernet::core::RepeatMode;
using covernet::core::ScenarioError;
using covernet::core::Vec3;
using ::testing::HasSubstr;

namespace {
const std::string kFig1 = R"(kind: camera_coverage
name: fig1
description: paper Fig. 1
horizon: 500
points:
  - {id: "1", position: [0, 0], quota: 0.3}
  - {id: "2", position: [5, 0], quota: 0.5}
  - {id: "3", position: [10, 0], quota: 0.6}
  - {id: "4", position: [15, 0], quota: 0.6}
  - {id: "5", position: [20, 0], quota: 0.5}
  - {id: "6", position: [25, 0], quota: 0.3}
cameras:
  - id: cam1
    range: 8
    speed: 1
    repeat: back_and_forth
    waypoints:
      - [0, 0]
      - [25, 0]
)";

// kFig1 with one substring replaced; the replaced text must occur.
std::string fig1_with(const std::string& from, const std::string& to) {
  std::string s = kFig1;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

ScenarioError error_from(const std::string& yaml) {
  return scenario_error_from([&] { parse_camera_scenario(yaml); }, yaml);
}
}  // namespace

TEST(CameraScenario, ReadsThePaperExample) {
  const CameraScenario s = parse_camera_scenario(kFig1);
  EXPECT_EQ(s.name, "fig1");
  EXPECT_EQ(s.description, "paper Fig. 1");
  EXPECT_EQ(s.horizon, 500.0);
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points[2].id, "3");
  EXPECT_EQ(s.points[2].position, (Vec3{10, 0, 0}));
  EXPECT_EQ(s.points[2].quota, 0.6);
  EXPECT_FALSE(s.three_dimensional);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].id, "cam1");
  EXPECT_EQ(s.cameras[0].range, 8.0);
  EXPECT_EQ(s.cameras[0].trajectory.repeat(), RepeatMode::back_and_forth);
  EXPECT_EQ(s.cameras[0].trajectory.cycle_duration(), 50.0);
}

TEST(CameraScenario, EvaluatesThePaperExampleExactly) {
  const auto result = evaluate_camera_scenario(parse_camera_scenario(kFig1));
  const std::vector<double> expected = {0.32, 0.52, 0.64, 0.64, 0.52, 0.32};
  ASSERT_EQ(result.coverage.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(result.coverage[i], expected[i], 1e-9);
  EXPECT_NEAR(result.scores.h1_mean, 1.48 / 3.0, 1e-9);
  EXPECT_NEAR(result.scores.h3_deviation, std::sqrt(0.0008), 1e-9);
  EXPECT_NEAR(result.scores.h4_uncovered_reduction, (0.02 / 0.7 + 0.04 + 0.1) / 3.0, 1e-9);
  EXPECT_NEAR(result.scores.h5_quota_shortfall, 0.0, 1e-9);
}

TEST(CameraScenario, DefaultsIdsAndQuota) {
  const auto s = parse_camera_scenario(R"(
horizon: 10
default_quota: 0.5
points:
  - position: [0, 0, 2]
  - {position: [1, 0], quota: 0.2}
cameras:
  - range: 3
    waypoints: [[0, 0, 5]]
)");
  EXPECT_EQ(s.points[0].id, "1");
  EXPECT_EQ(s.points[1].id, "2");
  EXPECT_EQ(s.points[0].quota, 0.5);
  EXPECT_EQ(s.points[1].quota, 0.2);
  EXPECT_EQ(s.points[0].position, (Vec3{0, 0, 2}));
  EXPECT_TRUE(s.three_dimensional);
  EXPECT_EQ(s.cameras[0].id, "1");
  EXPECT_EQ(s.cameras[0].trajectory.repeat(), RepeatMode::none);
  // A stationary camera 3 m above point 1 at range 3: distance 3 is not < 3.
  const auto result = evaluate_camera_scenario(s);
  EXPECT_EQ(result.coverage[0], 0.0);
}

TEST(CameraScenario, LongFormWaypoints) {
  const auto s = parse_camera_scenario(R"(
horizon: 100
points: [{position: [0, 0], quota: 0}]
cameras:
  - range: 1
    speed: 1
    repeat: loop
    start: 4
    waypoints:
      - {position: [0, 0], dwell: 2, speed: 5}
      - position: [10, 0]
)");
  const auto& t = s.cameras[0].trajectory;
  EXPECT_EQ(t.start_time(), 4.0);
  ASSERT_EQ(t.waypoints().size(), 2u);
  EXPECT_EQ(t.waypoints()[0].dwell, 2.0);
  EXPECT_EQ(t.waypoints()[0].leg_speed, 5.0);
  EXPECT_DOUBLE_EQ(t.cycle_duration(), 2.0 + 2.0 + 10.0);
}

// --- errors: each names the key ---------------------------------------------

TEST(CameraScenarioErrors, UnknownKeyIsNamedWithTheAllowedKeys) {
  const auto e = error_from(fig1_with("    speed: 1\n", "    spede: 1\n    speed: 1\n"));
  EXPECT_EQ(e.key_path(), "cameras[0].spede");
  EXPECT_THAT(e.what(), HasSubstr("unknown key 'spede' in cameras[0] (allowed: id, range, speed, "
                                  "repeat, start, waypoints)"));
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'speed'?"));
  EXPECT_EQ(e.line(), 15);
}

TEST(CameraScenarioErrors, UnknownTopLevelKey) {
  const auto e = error_from(kFig1 + "horizn: 3\n");
  EXPECT_EQ(e.key_path(), "horizn");
  EXPECT_THAT(e.what(), HasSubstr("unknown key 'horizn' at top level"));
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'horizon'?"));
}

TEST(CameraScenarioErrors, UnknownKeyInALongFormWaypoint) {
  const auto e = error_from(fig1_with("      - [25, 0]\n", "      - {position: [25, 0], wait: 3}\n"));
  EXPECT_EQ(e.key_path(), "cameras[0].waypoints[1].wait");
  EXPECT_THAT(e.what(), HasSubstr("(allowed: position, dwell, speed)"));
}

TEST(CameraScenarioErrors, OutOfRangeNamesKeyAndRange) {
  auto e = error_from(fig1_with("range: 8", "range: -3"));
  EXPECT_STREQ(e.what(), "cameras[0].range: must be in (0, inf), got -3");
  EXPECT_EQ(e.key_path(), "cameras[0].range");

  e = error_from(fig1_with("quota: 0.6}", "quota: 1.2}"));
  EXPECT_STREQ(e.what(), "points[2].quota: must be in [0, 1], got 1.2");

  e = error_from(fig1_with("horizon: 500", "horizon: 0"));
  EXPECT_STREQ(e.what(), "horizon: must be in (0, inf), got 0");

  e = error_from(fig1_with("speed: 1", "speed: 0"));
  EXPECT_STREQ(e.what(), "cameras[0].speed: must be in (0, inf), got 0");
}

TEST(CameraScenarioErrors, WrongTypeIsNamed) {
  auto e = error_from(fig1_with("speed: 1", "speed: fast"));
  EXPECT_STREQ(e.what(), "cameras[0].speed: expected a number, got 'fast'");
  EXPECT_EQ(e.key_path(), "cameras[0].speed");

  e = error_from(fig1_with("position: [5, 0]", "position: five"));
  EXPECT_STREQ(e.what(), "points[1].position: expected a list, got 'five'");

  e = error_from(fig1_with("position: [5, 0]", "position: [5, x]"));
  EXPECT_STREQ(e.what(), "points[1].position[1]: expected a number, got 'x'");

  e = error_from(fig1_with("      - [0, 0]\n", "      - 7\n"));
  EXPECT_THAT(e.what(), HasSubstr("cameras[0].waypoints[0]: expected a position"));
}

TEST(CameraScenarioErrors, MissingKeyIsNamed) {
  auto e = error_from(fig1_with("    range: 8\n", ""));
  EXPECT_STREQ(e.what(), "missing required key 'range' in cameras[0]");
  EXPECT_EQ(e.key_path(), "cameras[0].range");

  e = error_from(fig1_with("horizon: 500\n", ""));
  EXPECT_STREQ(e.what(), "missing required key 'horizon' at top level");

  e = error_from(fig1_with("    speed: 1\n", ""));
  EXPECT_STREQ(e.what(), "missing required key 'speed' in cameras[0]");

  e = error_from(fig1_with(", quota: 0.5}", "}"));
  EXPECT_EQ(e.key_path(), "points[1].quota");
  EXPECT_THAT(e.what(), HasSubstr("missing required key 'quota' in points[1]"));
  EXPECT_THAT(e.what(), HasSubstr("default_quota"));
}

TEST(CameraScenarioErrors, BadRepeatModeListsTheChoices) {
  const auto e = error_from(fig1_with("back_and_forth", "pingpong"));
  EXPECT_STREQ(e.what(), "cameras[0].repeat: must be one of none, loop, back_and_forth, got 'pingpong'");
}

TEST(CameraScenarioErrors, PositionNeedsTwoOrThreeNumbers) {
  const auto e = error_from(fig1_with("position: [5, 0]", "position: [5, 0, 1, 2]"));
  EXPECT_EQ(e.key_path(), "points[1].position");
  EXPECT_THAT(e.what(), HasSubstr("expected a position [x, y] or [x, y, z], got 4 numbers"));
}

TEST(CameraScenarioErrors, DuplicateIdsAreRejected) {
  const auto e = error_from(fig1_with("id: \"2\"", "id: \"1\""));
  EXPECT_EQ(e.key_path(), "points[1].id");
  EXPECT_THAT(e.what(), HasSubstr("duplicate id '1' (also points[0])"));
}

TEST(CameraScenarioErrors, EmptyListsAreRejected) {
  auto e = error_from(fig1_with("      - [0, 0]\n      - [25, 0]\n", "      []\n"));
  EXPECT_EQ(e.key_path(), "cameras[0].waypoints");
  EXPECT_THAT(e.what(), HasSubstr("needs at least one waypoint"));
}

TEST(CameraScenarioErrors, WrongKindIsNamed) {
  const auto e = error_from(fig1_with("kind: camera_coverage", "kind: area_mission"));
  EXPECT_EQ(e.key_path(), "kind");
  EXPECT_THAT(e.what(), HasSubstr("got 'area_mission'"));
}

TEST(CameraScenarioErrors, LastWaypointSpeedWithoutRepeatHasNoLeg) {
  std::string yaml = fig1_with("    repeat: back_and_forth\n", "");
  yaml.replace(yaml.find("      - [25, 0]\n"), 16, "      - {position: [25, 0], speed: 2}\n");
  const auto e = error_from(yaml);
  EXPECT_EQ(e.key_path(), "cameras[0].waypoints[1].speed");
  EXPECT_THAT(e.what(), HasSubstr("the last waypoint has no leg after it"));
}
