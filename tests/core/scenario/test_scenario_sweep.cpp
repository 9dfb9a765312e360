// Sweep grids: parsing KEY=V1,V2, the grid's order, and overrides written
// into the YAML document so that the scenario's own validation judges them.
#include "core/scenario/scenario_sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "area/area_scenario.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/scenario/yaml_reader.hpp"

using namespace covernet::core;
using ::testing::HasSubstr;

namespace {
const char* kMission =
    "area: {side: 256, depth: 3, split: 2}\nsn: {policy: bfs}\ngn: {mode: mobile_intermittent}\n"
    "faults:\n  - {action: kill, target: gn0, at: 10, restart_after: 5}\n";

AreaScenario with_override(const std::string& key, const std::string& value) {
  YAML::Node doc = YAML::Load(kMission);
  apply_override(doc, key, value);
  return load_area_scenario(YamlReader(doc));
}

std::string override_error(const std::string& key, const std::string& value) {
  try {
    with_override(key, value);
  } catch (const ScenarioError& e) {
    return e.key_path() + " | " + e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError for " << key << "=" << value;
  return "";
}
}  // namespace

TEST(ScenarioSweep, ParsesKeyAndValues) {
  const SweepAxis a = parse_sweep_axis("links.sn_gn.loss=0,0.1,0.3");
  EXPECT_EQ(a.key, "links.sn_gn.loss");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0", "0.1", "0.3"}));
  EXPECT_EQ(parse_sweep_axis("sn.policy=bfs").values, (std::vector<std::string>{"bfs"}));
}

TEST(ScenarioSweep, MalformedSweepsAreRejected) {
  for (const char* bad : {"links.sn_gn.loss", "=0,1", "links.sn_gn.loss=0,,1", "links.sn_gn.loss=", "a..b=1",
                          "faults[x].at=1"}) {
    EXPECT_THROW(parse_sweep_axis(bad), std::invalid_argument) << bad;
  }
}

TEST(ScenarioSweep, GridPutsTheBaselineFirstAndTheFirstAxisSlowest) {
  const std::vector<SweepSetting> grid =
      sweep_grid({parse_sweep_axis("links.sn_gn.loss=0,0.5"), parse_sweep_axis("sn.batch=5,10,20")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].label(), "links.sn_gn.loss=0,sn.batch=5");
  EXPECT_EQ(grid[1].label(), "links.sn_gn.loss=0,sn.batch=10");
  EXPECT_EQ(grid[5].label(), "links.sn_gn.loss=0.5,sn.batch=20");
  EXPECT_EQ(sweep_grid({}).size(), 1u);
  EXPECT_EQ(sweep_grid({}).front().label(), "baseline");
  EXPECT_THROW(sweep_grid({parse_sweep_axis("seed=1"), parse_sweep_axis("seed=2")}), std::invalid_argument);
}

TEST(ScenarioSweep, OverridesReachAnyKey) {
  EXPECT_DOUBLE_EQ(with_override("links.sn_gn.loss", "0.3").sn_gn.loss, 0.3);  // maps created
  EXPECT_EQ(with_override("sn.batch", "12").batch, 12u);
  EXPECT_EQ(with_override("sn.policy", "xy_sweep").policy, SensingPolicy::xy_sweep);
  EXPECT_DOUBLE_EQ(with_override("gn.range", "120").sn_gn.range, 120.0);
  EXPECT_DOUBLE_EQ(with_override("faults[0].at", "42").faults.at(0).at, 42.0);
  const AreaScenario outage = with_override("links.gn_gateway.outages", "[{start: 100, end: 300}]");
  ASSERT_EQ(outage.gn_gateway.outages.size(), 1u);
  EXPECT_DOUBLE_EQ(outage.gn_gateway.outages[0].end, 300.0);
}

TEST(ScenarioSweep, BadKeysAndValuesFailWithTheScenariosMessage) {
  EXPECT_THAT(override_error("links.sn_gn.loos", "0.1"), HasSubstr("unknown key 'loos'"));
  EXPECT_THAT(override_error("links.sn_gn.loss", "1.5"), HasSubstr("links.sn_gn.loss"));
  EXPECT_THAT(override_error("sn.policy", "zigzag"), HasSubstr("sn.policy"));
  EXPECT_THAT(override_error("area.side.x", "1"), HasSubstr("area.side"));
  EXPECT_THAT(override_error("faults[3].at", "1"), HasSubstr("no list item [3]"));
}

// Why #5: `--sweep 'sn=[1'` gave yaml-cpp's raw message.
TEST(ScenarioSweep, AMalformedValueNamesTheSweptKey) {
  EXPECT_THAT(override_error("sn", "[1"), HasSubstr("sn | --sweep sn: value '[1' is not valid YAML"));
}
