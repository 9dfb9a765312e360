// `covernet sim` of a scatter scenario end to end: the run folder holds
// summary.json, scatter_run.csv (one row per drop) and scatter_map.svg, the
// table is printed; a bad scatter scenario exits 2 naming the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;

std::filesystem::path scratch_dir() { return covernet::testing::scratch_dir("scatter-sim-tests"); }

CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch_dir());
}

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::string kScenarios = COVERNET_SCENARIO_DIR;

[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch_dir()));

}  // namespace

TEST(ScatterSimCommand, PaperScenarioWritesTheRunFolder) {
  const auto out = scratch_dir() / "paper";
  const auto r = run_cli("sim '" + kScenarios + "/scatter-paper.yaml' -q --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scatter, smi, 1 drone"));
  EXPECT_THAT(r.out, HasSubstr("drops    12 of 12 recorded"));

  const auto csv = lines_of(out / "scatter_run.csv");
  ASSERT_EQ(csv.size(), 13u);
  EXPECT_EQ(csv[0], "sensor,drone,target_index,target_x,target_y,landed_x,landed_y,delta,cumulative_delta,t");
  EXPECT_THAT(csv[1], ::testing::StartsWith("0,uav0,12,2,2,"));  // the centre first
  EXPECT_THAT(csv[12], ::testing::StartsWith("11,uav0,"));

  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary.at("kind"), "scatter");
  EXPECT_EQ(summary.at("drops_recorded"), 12);
  EXPECT_EQ(summary.at("drops_made"), 12);
  EXPECT_EQ(summary.at("mode"), "sim");
  EXPECT_GT(summary.at("cumulative_delta").get<double>(), 0.0);
  // One re-plan per drop commanded, each a measured, finite wall time within the run's.
  EXPECT_EQ(summary.at("replan_plans"), 12);
  for (const char* key : {"replan_p50_ms", "replan_max_ms", "replan_mean_ms", "replan_total_ms"}) {
    const double ms = summary.at(key).get<double>();
    EXPECT_TRUE(std::isfinite(ms) && ms > 0.0) << key << " = " << ms;
  }
  EXPECT_LE(summary.at("replan_p50_ms").get<double>(), summary.at("replan_max_ms").get<double>());
  EXPECT_LE(summary.at("replan_total_ms").get<double>(), 1000.0 * summary.at("wall_s").get<double>());

  std::ifstream svg(out / "scatter_map.svg");
  const std::string text{std::istreambuf_iterator<char>(svg), {}};
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr(">12</text>"));  // the last landing is numbered
}

TEST(ScatterSimCommand, TwoDronesShareTheDrops) {
  const auto out = scratch_dir() / "two";
  const auto r = run_cli("sim '" + kScenarios + "/scatter-two-drones.yaml' -q --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines_of(out / "scatter_run.csv");
  ASSERT_EQ(csv.size(), 13u);
  int uav1 = 0;
  for (const auto& line : csv) uav1 += line.find(",uav1,") != std::string::npos ? 1 : 0;
  EXPECT_GT(uav1, 0);
  EXPECT_LT(uav1, 12);
}

TEST(ScatterSimCommand, BadScatterScenarioExitsTwoNamingTheKey) {
  const auto bad = scratch_dir() / "bad.yaml";
  std::ofstream(bad) << "kind: scatter\nplanner:\n  sensors: 40\n";
  const auto r = run_cli("sim '" + bad.string() + "' --out '" + (scratch_dir() / "bad").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("planner.sensors: must be in [1, 25], got 40"));

  std::ofstream(bad) << "kind: scater\n";
  const auto k = run_cli("sim '" + bad.string() + "' --out '" + (scratch_dir() / "bad").string() + "'");
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_THAT(k.err, HasSubstr("kind: must be one of"));

  // The launcher refuses it too, before starting any process.
  std::ofstream(bad) << "kind: scatter\ndrones: {count: 2, homes: [[0, -2]]}\n";
  const auto run = run_cli("run '" + bad.string() + "' --out '" + (scratch_dir() / "bad-run").string() + "'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("drones.homes: needs one home per drone"));
}
