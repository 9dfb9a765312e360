// Loading area scenarios: the shipped files, the per-mode defaults, and errors
// that name the offending key.
#include "area/area_scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "area/area_mission.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "scenario_error_from.hpp"

using namespace covernet::core;
using ::testing::HasSubstr;

namespace {

const char* kMinimal = "area: {side: 1024}\nsn: {policy: bfs}\ngn: {mode: full_fixed}\n";

AreaScenario parse(const std::string& text) { return load_area_scenario(YamlReader::parse(text)); }

ScenarioError error_from(const std::string& text) {
  return scenario_error_from([&] { parse(text); }, text);
}

std::string with(const std::string& area, const std::string& sn, const std::string& gn,
                 const std::string& rest = "") {
  return "area: {" + area + "}\nsn: {" + sn + "}\ngn: {" + gn + "}\n" + rest;
}

}  // namespace

TEST(AreaScenario, LoadsEveryShippedAreaScenario) {
  const std::filesystem::path dir = std::filesystem::path(COVERNET_SOURCE_DIR) / "deploy/scenarios";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // The paper's nine; the area-swarm-* files are covernet's multi-GN extension.
    if (name.rfind("area-", 0) == 0 && name.rfind("area-swarm-", 0) != 0 &&
        entry.path().extension() == ".yaml")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 9u) << "3 policies x 3 connection modes";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const AreaScenario s = load_area_scenario_file(file.string());
    const std::string stem = file.stem().string();
    EXPECT_EQ(s.name, stem);
    // The paper's Table 2 everywhere.
    EXPECT_EQ(s.side, 1024.0);
    EXPECT_EQ(s.depth, 5);
    EXPECT_EQ(s.split, 2);
    EXPECT_EQ(s.sn_speed, 5.0);
    EXPECT_EQ(s.sensing_time, 10.0);
    EXPECT_EQ(s.batch, 5u);
    EXPECT_EQ(s.dt, 0.5);
    const std::string policy = stem.substr(5, stem.find('-', 5) - 5);
    const std::string mode = stem.substr(stem.rfind('-') + 1);
    const SensingPolicy want_policy = policy == "bfs"  ? SensingPolicy::bfs
                                      : policy == "xy" ? SensingPolicy::xy_sweep
                                                       : SensingPolicy::eddy_sweep;
    EXPECT_EQ(s.policy, want_policy);
    const ConnectionMode want_mode = mode == "full"     ? ConnectionMode::full_fixed
                                     : mode == "mobile" ? ConnectionMode::mobile_intermittent
                                                        : ConnectionMode::fixed_intermittent;
    EXPECT_EQ(s.mode, want_mode);
    EXPECT_EQ(s.sn_gn.range, default_range(want_mode));
    // And the mission it describes can be built.
    const AreaMission mission(s);
    EXPECT_EQ(mission.agents().size(), 7u);
    for (const AgentSpec& a : mission.agents()) {
      MemoryBundleStore store;
      EXPECT_EQ(mission.make_agent(a.id, store)->id(), a.id);
    }
  }
}

TEST(AreaScenario, DefaultsFollowTheConnectionMode) {
  for (const auto& [mode, range] : std::vector<std::pair<std::string, double>>{
           {"full_fixed", 724.0}, {"mobile_intermittent", 362.0}, {"fixed_intermittent", 100.0}}) {
    const AreaScenario s = parse(with("side: 1024", "policy: xy_sweep", "mode: " + mode));
    EXPECT_EQ(s.sn_gn.range, range) << mode;
    EXPECT_EQ(s.mode, parse_connection_mode(mode));
    // Links without a links section: lossless, no outages; only sn_gn has a range.
    EXPECT_EQ(s.sn_gn.loss, 0.0);
    EXPECT_TRUE(s.sn_gn.outages.empty());
    EXPECT_EQ(s.gn_gateway.range, std::numeric_limits<double>::infinity());
    EXPECT_EQ(s.gateway_ground.range, std::numeric_limits<double>::infinity());
  }
  // A links section does not reset the mode's range.
  const AreaScenario s = parse(
      with("side: 1024", "policy: bfs", "mode: mobile_intermittent", "links:\n  sn_gn: {loss: 0.25}\n"));
  EXPECT_EQ(s.sn_gn.range, 362.0);
  EXPECT_EQ(s.sn_gn.loss, 0.25);
  // An explicit range wins.
  EXPECT_EQ(parse(with("side: 1024", "policy: bfs", "mode: fixed_intermittent, range: 150")).sn_gn.range,
            150.0);
}

TEST(AreaScenario, OtherDefaults) {
  const AreaScenario s = parse(kMinimal);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.dt, 0.5);
  EXPECT_EQ(s.time_limit, 100000.0);
  EXPECT_EQ(s.limit_step(), 200000u);
  EXPECT_EQ(s.depth, 5);
  EXPECT_EQ(s.split, 2);
  EXPECT_TRUE(s.level_weights.empty());
  EXPECT_EQ(s.sn_speed, 5.0);
  EXPECT_EQ(s.sensing_time, 10.0);
  EXPECT_EQ(s.batch, 5u);
  EXPECT_EQ(s.gn_speed, 5.0);
  EXPECT_EQ(s.ack_timeout_steps, 2u);
  EXPECT_EQ(s.sn_count(), 4);
  EXPECT_EQ(s.sub_area_side(), 512.0);
  EXPECT_EQ(s.sub_area_blocks(), 16);
  // SN i's sub-area, in the GN's patrol order.
  EXPECT_EQ(s.sub_area_origin(0), (Vec3{0, 0, 0}));
  EXPECT_EQ(s.sub_area_origin(1), (Vec3{512, 0, 0}));
  EXPECT_EQ(s.sub_area_origin(2), (Vec3{512, 512, 0}));
  EXPECT_EQ(s.sub_area_origin(3), (Vec3{0, 512, 0}));
}

TEST(AreaScenario, ReadsEveryKey) {
  const AreaScenario s = parse(R"(
kind: area
name: custom
description: every key
seed: 77
time: {step: 0.25, limit: 100}
area: {side: 256, depth: 3, split: 4, level_weights: [0.5, 0.25, 0.25]}
sn: {policy: eddy_sweep, speed: 2.5, sensing_time: 4, batch: 3}
gn: {mode: mobile_intermittent, speed: 7, range: 90}
links:
  sn_gn: {loss: 0.1, outages: [{start: 5, end: 6.5}]}
  gn_gateway: {loss: 0.2}
  gateway_ground: {outages: [{start: 0, end: 1}, {start: 3, end: 4}]}
dtn: {lifetime: 500, ack_timeout_steps: 4}
)");
  EXPECT_EQ(s.name, "custom");
  EXPECT_EQ(s.seed, 77u);
  EXPECT_EQ(s.dt, 0.25);
  EXPECT_EQ(s.limit_step(), 400u);
  EXPECT_EQ(s.side, 256.0);
  EXPECT_EQ(s.split, 4);
  EXPECT_EQ(s.level_weights, (std::vector<double>{0.5, 0.25, 0.25}));
  EXPECT_EQ(s.policy, SensingPolicy::eddy_sweep);
  EXPECT_EQ(s.batch, 3u);
  EXPECT_EQ(s.gn_speed, 7.0);
  EXPECT_EQ(s.sn_gn.range, 90.0);
  EXPECT_EQ(s.sn_gn.loss, 0.1);
  ASSERT_EQ(s.sn_gn.outages.size(), 1u);
  EXPECT_EQ(s.sn_gn.outages[0].start, 5.0);
  EXPECT_EQ(s.sn_gn.outages[0].end, 6.5);
  EXPECT_EQ(s.gn_gateway.loss, 0.2);
  EXPECT_EQ(s.gateway_ground.outages.size(), 2u);
  EXPECT_EQ(s.bundle_lifetime, 500.0);
  EXPECT_EQ(s.ack_timeout_steps, 4u);
  EXPECT_EQ(s.sn_count(), 16);
  EXPECT_EQ(s.sub_area_blocks(), 2);
  EXPECT_EQ(s.sub_area_origin(4), (Vec3{192, 64, 0}));  // row 1 runs back along -x
  EXPECT_EQ(s.sub_area_origin(7), (Vec3{0, 64, 0}));
}

TEST(AreaScenario, UnknownKeyIsNamed) {
  const ScenarioError e = error_from(with("side: 1024", "policy: bfs, sped: 5", "mode: full_fixed"));
  EXPECT_EQ(e.key_path(), "sn.sped");
  EXPECT_THAT(e.what(), HasSubstr("unknown key 'sped'"));
  EXPECT_THAT(e.what(), HasSubstr("speed"));
  const ScenarioError top = error_from(std::string(kMinimal) + "colour: red\n");
  EXPECT_EQ(top.key_path(), "colour");
  // The SN-GN range belongs to gn.range, not to the link.
  const ScenarioError link = error_from(std::string(kMinimal) + "links:\n  sn_gn: {range: 50}\n");
  EXPECT_EQ(link.key_path(), "links.sn_gn.range");
  EXPECT_EQ(error_from(std::string(kMinimal) + "links:\n  bogus: {loss: 0}\n").key_path(), "links.bogus");
}

TEST(AreaScenario, MissingRequiredKeyIsNamed) {
  EXPECT_THAT(error_from("sn: {policy: bfs}\ngn: {mode: full_fixed}\n").what(), HasSubstr("area"));
  const ScenarioError side = error_from("area: {depth: 3}\nsn: {policy: bfs}\ngn: {mode: full_fixed}\n");
  EXPECT_EQ(side.key_path(), "area.side");
  EXPECT_EQ(error_from(with("side: 1", "speed: 5", "mode: full_fixed")).key_path(), "sn.policy");
}

TEST(AreaScenario, SplitMustBeAPowerOfTwo) {
  const ScenarioError e = error_from(with("side: 1024, split: 3", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(e.key_path(), "area.split");
  EXPECT_THAT(e.what(), HasSubstr("area.split"));
  EXPECT_THAT(e.what(), HasSubstr("power of two"));
  const ScenarioError big =
      error_from(with("side: 1024, depth: 2, split: 8", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(big.key_path(), "area.split");
  EXPECT_THAT(big.what(), HasSubstr("2^depth = 4"));
  EXPECT_EQ(error_from(with("side: 1024, split: 0", "policy: bfs", "mode: full_fixed")).key_path(),
            "area.split");
  EXPECT_EQ(parse(with("side: 1024, depth: 2, split: 4", "policy: bfs", "mode: full_fixed")).split, 4);
  EXPECT_EQ(parse(with("side: 1024, split: 1", "policy: bfs", "mode: full_fixed")).sn_count(), 1);
}

TEST(AreaScenario, GnCountDefaultsToOneAndNamesEveryGn) {
  const AreaScenario one = parse(kMinimal);
  EXPECT_EQ(one.gn_count, 1);
  EXPECT_EQ(one.agent_ids(),
            (std::vector<std::string>{"sn0", "sn1", "sn2", "sn3", "gn0", "gateway", "ground_station"}));
  const AreaScenario two = parse(with("side: 1024, split: 4", "policy: bfs", "mode: full_fixed, count: 2"));
  EXPECT_EQ(two.gn_count, 2);
  const std::vector<std::string> ids = two.agent_ids();
  ASSERT_EQ(ids.size(), 16u + 2u + 2u);
  EXPECT_EQ(ids[16], "gn0");
  EXPECT_EQ(ids[17], "gn1");
  // A fault may target any of them, and no GN beyond them.
  EXPECT_EQ(parse(with("side: 1024, split: 4", "policy: bfs", "mode: full_fixed, count: 2",
                       "faults: [{action: kill, target: gn1, at: 5, restart_after: 1}]"))
                .faults.size(),
            1u);
  const ScenarioError gn2 =
      error_from(with("side: 1024, split: 4", "policy: bfs", "mode: full_fixed, count: 2",
                      "faults: [{action: kill, target: gn2, at: 5, restart_after: 1}]"));
  EXPECT_THAT(gn2.what(), HasSubstr("gn2"));
}

TEST(AreaScenario, GnCountMustBeBetweenOneAndTheSns) {
  const ScenarioError zero = error_from(with("side: 1024", "policy: bfs", "mode: full_fixed, count: 0"));
  EXPECT_EQ(zero.key_path(), "gn.count");
  const ScenarioError many = error_from(with("side: 1024", "policy: bfs", "mode: full_fixed, count: 5"));
  EXPECT_EQ(many.key_path(), "gn.count");
  EXPECT_THAT(many.what(), HasSubstr("gn.count"));
  EXPECT_THAT(many.what(), HasSubstr("number of SNs (area.split² = 4)"));
  EXPECT_THAT(many.what(), HasSubstr("got 5"));
  EXPECT_EQ(error_from(with("side: 1024", "policy: bfs", "mode: full_fixed, count: 1.5")).key_path(),
            "gn.count");
  EXPECT_EQ(error_from(with("side: 1024", "policy: bfs", "mode: full_fixed, count: two")).key_path(),
            "gn.count");
  EXPECT_EQ(parse(with("side: 1024", "policy: bfs", "mode: full_fixed, count: 4")).gn_count, 4);
}

TEST(AreaScenario, EachGnHoversAtTheCentreOfItsPart) {
  const AreaScenario one = parse(kMinimal);
  EXPECT_EQ(one.gn_part_centre(0), (Vec3{512, 512, 0}));
  // split 4, 2 GNs: gn0 the lower two rows of sub-areas, gn1 the upper two.
  const AreaScenario two = parse(with("side: 1024, split: 4", "policy: bfs", "mode: full_fixed, count: 2"));
  EXPECT_EQ(two.gn_part_centre(0), (Vec3{512, 256, 0}));
  EXPECT_EQ(two.gn_part_centre(1), (Vec3{512, 768, 0}));
  for (int i = 0; i < 8; ++i) EXPECT_EQ(two.gn_serving(i), 0);
  for (int i = 8; i < 16; ++i) EXPECT_EQ(two.gn_serving(i), 1);
  // One GN per SN: each hovers over its SN's sub-area.
  const AreaScenario four = parse(with("side: 1024", "policy: bfs", "mode: full_fixed, count: 4"));
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(four.gn_part_centre(g), (four.sub_area_origin(g) + Vec3{256, 256, 0})) << "gn" << g;
  }
}

TEST(AreaScenario, LevelWeightsMustMatchDepthAndSumToOne) {
  const ScenarioError length =
      error_from(with("side: 1024, depth: 3, level_weights: [0.5, 0.5]", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(length.key_path(), "area.level_weights");
  EXPECT_THAT(length.what(), HasSubstr("one weight per level (3), got 2"));
  const ScenarioError sum = error_from(
      with("side: 1024, depth: 3, level_weights: [0.5, 0.25, 0.2]", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(sum.key_path(), "area.level_weights");
  EXPECT_THAT(sum.what(), HasSubstr("must sum to 1"));
  const ScenarioError negative =
      error_from(with("side: 1024, depth: 2, level_weights: [1.5, -0.5]", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(negative.key_path(), "area.level_weights[1]");
}

TEST(AreaScenario, OutageMustEndAfterItStarts) {
  for (const char* outage : {"{start: 10, end: 5}", "{start: 10, end: 10}"}) {
    const ScenarioError e = error_from(
        std::string(kMinimal) + "links:\n  gn_gateway:\n    outages: [{start: 1, end: 2}, " + outage + "]\n");
    EXPECT_EQ(e.key_path(), "links.gn_gateway.outages[1]") << outage;
    EXPECT_THAT(e.what(), HasSubstr("links.gn_gateway.outages[1]"));
    EXPECT_THAT(e.what(), HasSubstr("end must be greater than start"));
  }
  EXPECT_EQ(error_from(std::string(kMinimal) + "links:\n  sn_gn: {outages: [{start: 1}]}\n").key_path(),
            "links.sn_gn.outages[0].end");
}

TEST(AreaScenario, LossMustBeAProbability) {
  const ScenarioError e = error_from(std::string(kMinimal) + "links:\n  gateway_ground: {loss: 1.5}\n");
  EXPECT_EQ(e.key_path(), "links.gateway_ground.loss");
  EXPECT_THAT(e.what(), HasSubstr("1.5"));
  EXPECT_EQ(error_from(std::string(kMinimal) + "links:\n  sn_gn: {loss: -0.1}\n").key_path(),
            "links.sn_gn.loss");
  EXPECT_EQ(parse(std::string(kMinimal) + "links:\n  sn_gn: {loss: 1}\n").sn_gn.loss, 1.0);
}

TEST(AreaScenario, WrongTypesAreNamed) {
  const ScenarioError side = error_from(with("side: big", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(side.key_path(), "area.side");
  EXPECT_THAT(side.what(), HasSubstr("expected a number"));
  const ScenarioError batch = error_from(with("side: 1024", "policy: bfs, batch: 2.5", "mode: full_fixed"));
  EXPECT_EQ(batch.key_path(), "sn.batch");
  EXPECT_THAT(batch.what(), HasSubstr("integer"));
  const ScenarioError time = error_from(std::string(kMinimal) + "time: 5\n");
  EXPECT_EQ(time.key_path(), "time");
  EXPECT_THAT(time.what(), HasSubstr("expected a map"));
  const ScenarioError weights =
      error_from(with("side: 1024, depth: 1, level_weights: 1", "policy: bfs", "mode: full_fixed"));
  EXPECT_EQ(weights.key_path(), "area.level_weights");
  const ScenarioError mode = error_from(with("side: 1024", "policy: bfs", "mode: sometimes"));
  EXPECT_EQ(mode.key_path(), "gn.mode");
  EXPECT_THAT(mode.what(), HasSubstr("full_fixed"));
  const ScenarioError policy = error_from(with("side: 1024", "policy: zigzag", "mode: full_fixed"));
  EXPECT_EQ(policy.key_path(), "sn.policy");
  EXPECT_EQ(error_from(std::string(kMinimal) + "kind: camera\n").key_path(), "kind");
}

TEST(AreaScenario, OutOfRangeValuesAreNamed) {
  EXPECT_EQ(error_from(with("side: 1024, depth: 13", "policy: bfs", "mode: full_fixed")).key_path(),
            "area.depth");
  EXPECT_EQ(error_from(with("side: 1024", "policy: bfs", "mode: full_fixed, range: 0")).key_path(),
            "gn.range");
  EXPECT_EQ(error_from(std::string(kMinimal) + "time: {step: 0}\n").key_path(), "time.step");
  EXPECT_EQ(error_from(std::string(kMinimal) + "dtn: {ack_timeout_steps: 1}\n").key_path(),
            "dtn.ack_timeout_steps");
}
