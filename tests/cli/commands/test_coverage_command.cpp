// `covernet coverage` end to end: the shipped scenario files give the paper's
// numbers, and bad input exits 2 with a message naming the file and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;
using covernet::testing::quoted;

std::filesystem::path scratch_dir() { return covernet::testing::scratch_dir("cli-tests"); }

CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch_dir());
}

std::string scenario(const std::string& name) { return std::string(COVERNET_SCENARIO_DIR) + "/" + name; }

// Writes the shipped Fig. 1 scenario with one substring replaced to a scratch file.
std::string fig1_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(scenario("seed000-fig1.yaml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) yaml.replace(at, from.size(), to);
  const auto path = scratch_dir() / name;
  std::ofstream(path) << yaml;
  return path.string();
}

[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch_dir()));

}  // namespace

TEST(CoverageCommand, Fig1JsonGivesThePaperNumbers) {
  const CommandResult run = run_cli("coverage " + quoted(scenario("seed000-fig1.yaml")) + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  const std::vector<double> expected = {0.32, 0.52, 0.64, 0.64, 0.52, 0.32};
  ASSERT_EQ(doc["coverage"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(doc["coverage"][i].get<double>(), expected[i], 1e-9);
    EXPECT_NEAR(doc["points"][i]["coverage"].get<double>(), expected[i], 1e-9);
    EXPECT_TRUE(doc["points"][i]["achieved"].get<bool>());
  }
  EXPECT_EQ(doc["points"][0]["id"], "1");
  EXPECT_EQ(doc["points"][2]["position"], nlohmann::json::array({10, 0}));
  EXPECT_EQ(doc["horizon"].get<double>(), 500.0);
  EXPECT_NEAR(doc["H1"].get<double>(), 1.48 / 3.0, 1e-9);
  EXPECT_NEAR(doc["H2"].get<double>(), 1.48 / 3.0, 1e-9);
  EXPECT_NEAR(doc["H3"].get<double>(), std::sqrt(0.0008), 1e-9);
  EXPECT_NEAR(doc["H4"].get<double>(), (0.02 / 0.7 + 0.04 + 0.1) / 3.0, 1e-9);
  EXPECT_NEAR(doc["H5"].get<double>(), 0.0, 1e-9);
  // Paper, printed digits (H3 = 0.029 and H4 = 0.057 hold only within one unit
  // of the last digit: see test_coverage_functions.cpp).
  EXPECT_NEAR(doc["H1"].get<double>(), 0.49, 0.005);
  EXPECT_NEAR(doc["H3"].get<double>(), 0.029, 0.001);
  EXPECT_NEAR(doc["H4"].get<double>(), 0.057, 0.001);
}

TEST(CoverageCommand, Fig1UniformQuotaJson) {
  const CommandResult run = run_cli("coverage " + quoted(scenario("seed000-fig1-uniform.yaml")) + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_NEAR(doc["H2"].get<double>(), (0.52 + 0.64) / 3.0, 1e-9);
  EXPECT_NEAR(doc["H3"].get<double>(), std::sqrt(0.0524 / 3.0), 1e-9);
  EXPECT_NEAR(doc["H2"].get<double>(), 0.39, 0.005);
  EXPECT_NEAR(doc["H3"].get<double>(), 0.13, 0.005);
  EXPECT_FALSE(doc["points"][0]["achieved"].get<bool>());
  EXPECT_TRUE(doc["points"][1]["achieved"].get<bool>());
}

TEST(CoverageCommand, TablePrintsEveryPointAndScore) {
  const CommandResult run = run_cli("coverage " + quoted(scenario("seed000-fig1.yaml")));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("seed000-fig1: horizon 500 s, 6 points, 1 camera"));
  EXPECT_THAT(run.out, HasSubstr("id  position  quota  C_u       achieved\n"));
  EXPECT_THAT(run.out, HasSubstr("1   (0, 0)    0.3    0.320000  yes\n"));
  EXPECT_THAT(run.out, HasSubstr("3   (10, 0)   0.6    0.640000  yes\n"));
  for (const char* h : {"H1", "H2", "H3", "H4", "H5"}) EXPECT_THAT(run.out, HasSubstr(h));
  EXPECT_THAT(run.out, HasSubstr("0.028284"));
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST(CoverageCommand, UnknownKeyExitsTwoNamingFileAndKey) {
  const auto file = fig1_variant("unknown-key.yaml", "    repeat: back_and_forth", "    repaet: loop");
  const CommandResult run = run_cli("coverage " + quoted(file) + " --json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_THAT(run.err, HasSubstr(file + ":21: unknown key 'repaet' in cameras[0] (allowed: "));
  EXPECT_THAT(run.err, HasSubstr("did you mean 'repeat'?"));
}

TEST(CoverageCommand, MisspeltRequiredKeyExitsTwoWithAHint) {
  const auto file = fig1_variant("misspelt-key.yaml", "    speed: 1 ", "    spede: 1 ");
  const CommandResult run = run_cli("coverage " + quoted(file));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("missing required key 'speed' in cameras[0] (is 'spede' a typo?)"));
}

TEST(CoverageCommand, OutOfRangeExitsTwoNamingKeyAndRange) {
  const auto file = fig1_variant("out-of-range.yaml", "range: 8 ", "range: -3 ");
  const CommandResult run = run_cli("coverage " + quoted(file));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr(file + ":19: cameras[0].range: must be in (0, inf), got -3"));
}

TEST(CoverageCommand, WrongTypeExitsTwo) {
  const auto file = fig1_variant("wrong-type.yaml", "horizon: 500", "horizon: [500]");
  const CommandResult run = run_cli("coverage " + quoted(file));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("horizon: expected a number, got a list"));
}

TEST(CoverageCommand, MissingFileExitsTwo) {
  const CommandResult run = run_cli("coverage /nonexistent/covernet/missing.yaml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err,
              HasSubstr("cannot read /nonexistent/covernet/missing.yaml: no such file or directory"));
}

TEST(CoverageCommand, MalformedYamlExitsTwo) {
  const auto file = fig1_variant("malformed.yaml", "horizon: 500", "horizon: [500");
  const CommandResult run = run_cli("coverage " + quoted(file));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("invalid YAML"));
}

TEST(CoverageCommand, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(run_cli("coverage").exit_code, 2);
  EXPECT_EQ(run_cli("coverage " + quoted(scenario("seed000-fig1.yaml")) + " --bogus").exit_code, 2);
  EXPECT_EQ(run_cli("").exit_code, 2);
  const CommandResult help = run_cli("coverage --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--json"));
}
