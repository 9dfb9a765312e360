// The scenario's `faults:` list: what it accepts and the errors that name the key.
#include "core/mission/fault.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "area/area_scenario.hpp"
#include "scenario_error_from.hpp"

using namespace covernet::core;
using ::testing::HasSubstr;

namespace {

const std::string kMission =
    "area: {side: 256, depth: 3, split: 2}\nsn: {policy: bfs}\ngn: {mode: mobile_intermittent}\n"
    "time: {limit: 1000}\n";

AreaScenario parse(const std::string& faults) {
  return load_area_scenario(YamlReader::parse(kMission + "faults:\n" + faults));
}

ScenarioError error_from(const std::string& faults) {
  return scenario_error_from([&] { parse(faults); }, faults);
}

}  // namespace

TEST(ScenarioFaults, AbsentMeansNone) {
  EXPECT_TRUE(load_area_scenario(YamlReader::parse(kMission)).faults.empty());
}

TEST(ScenarioFaults, ReadsKillAndFreezeInTimeOrder) {
  const AreaScenario s = parse(
      "  - {action: freeze, target: gateway, at: 300, duration: 50}\n"
      "  - {action: kill, target: gn0, at: 100, restart_after: 30}\n"
      "  - {action: kill, target: ground_station, at: 100.5, restart_after: 0}\n");
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].action, FaultAction::kill);
  EXPECT_EQ(s.faults[0].target, "gn0");
  EXPECT_DOUBLE_EQ(s.faults[0].at, 100.0);
  EXPECT_DOUBLE_EQ(s.faults[0].duration, 30.0);
  EXPECT_EQ(s.faults[1].target, "ground_station");
  EXPECT_EQ(s.faults[2].action, FaultAction::freeze);
  EXPECT_DOUBLE_EQ(s.faults[2].end(), 350.0);
}

TEST(ScenarioFaults, UnknownTargetNamesTheValidIds) {
  const ScenarioError e = error_from("  - {action: kill, target: gn1, at: 10, restart_after: 5}\n");
  EXPECT_EQ(e.key_path(), "faults[0].target");
  EXPECT_THAT(e.what(), HasSubstr("gn1"));
  EXPECT_THAT(e.what(), HasSubstr("sn0, sn1, sn2, sn3, gn0, gateway, ground_station"));
}

TEST(ScenarioFaults, ActionAndItsDurationKeyAreChecked) {
  EXPECT_EQ(error_from("  - {action: reboot, target: gn0, at: 10}\n").key_path(), "faults[0].action");
  EXPECT_EQ(error_from("  - {action: kill, target: gn0, at: 10}\n").key_path(), "faults[0].restart_after");
  EXPECT_EQ(error_from("  - {action: freeze, target: gn0, at: 10}\n").key_path(), "faults[0].duration");
  // A kill's time is restart_after, not duration.
  const ScenarioError wrong_key =
      error_from("  - {action: kill, target: gn0, at: 10, restart_after: 5, duration: 5}\n");
  EXPECT_EQ(wrong_key.key_path(), "faults[0].duration");
  EXPECT_EQ(error_from("  - {action: kill, target: gn0, at: 10, restart_after: -1}\n").key_path(),
            "faults[0].restart_after");
}

TEST(ScenarioFaults, TimeMustLieInTheMission) {
  const ScenarioError e = error_from("  - {action: kill, target: gn0, at: 2000, restart_after: 5}\n");
  EXPECT_EQ(e.key_path(), "faults[0].at");
  EXPECT_THAT(e.what(), HasSubstr("[0, 1000]"));
  EXPECT_EQ(error_from("  - {action: kill, target: gn0, at: -1, restart_after: 5}\n").key_path(),
            "faults[0].at");
}

TEST(ScenarioFaults, OverlappingFaultsOnOneTargetAreErrors) {
  const ScenarioError e = error_from(
      "  - {action: kill, target: gn0, at: 10, restart_after: 20}\n"
      "  - {action: freeze, target: gn0, at: 25, duration: 5}\n");
  EXPECT_EQ(e.key_path(), "faults[1]");
  EXPECT_THAT(e.what(), HasSubstr("overlaps faults[0]"));
  // Back to back is fine, and so is the same time on another target.
  EXPECT_NO_THROW(
      parse("  - {action: kill, target: gn0, at: 10, restart_after: 20}\n"
            "  - {action: freeze, target: gn0, at: 30, duration: 5}\n"
            "  - {action: kill, target: sn1, at: 10, restart_after: 20}\n"));
  EXPECT_EQ(error_from("  - {action: kill, target: sn1, at: 10, restart_after: 0}\n"
                       "  - {action: kill, target: sn1, at: 10, restart_after: 0}\n")
                .key_path(),
            "faults[1]");
}
