// The real agent binaries refuse bad input with exit code 2 and a message
// naming the problem, before they open a store or join the bus.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/covernet_runner.hpp"

namespace covernet::testing {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = scratch_dir("process-errors");
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup(d));
    return d;
  }();
  return dir;
}

std::string area_scenario() { return std::string(COVERNET_TEST_SCENARIO_DIR) + "/small-bfs-mobile.yaml"; }

TEST(AgentProcessErrors, AnIdThatIsNotOfThisRoleExitsTwo) {
  const auto run_dir = scratch() / "wrong-id";
  const CommandResult r = run_program(
      COVERNET_SN_BIN,
      "--scenario " + quoted(area_scenario()) + " --id gn0 --run-dir " + quoted(run_dir.string()), scratch());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out + r.err, HasSubstr("'gn0' is not a sn of this mission"));
  EXPECT_FALSE(std::filesystem::exists(run_dir / "stores" / "gn0.db")) << "no store is opened for a wrong id";
}

TEST(AgentProcessErrors, ABadScenarioExitsTwoNamingTheKey) {
  const auto bad = scratch() / "bad.yaml";
  std::ifstream good(area_scenario());
  std::ostringstream text;
  text << good.rdbuf();
  std::string yaml = text.str();
  const std::string speed = "sn: {policy: bfs, speed: 5";
  ASSERT_NE(yaml.find(speed), std::string::npos);
  yaml.replace(yaml.find(speed), speed.size(), "sn: {policy: bfs, speed: -3");
  std::ofstream(bad) << yaml;
  const CommandResult r = run_program(
      COVERNET_SN_BIN,
      "--scenario " + quoted(bad.string()) + " --id sn0 --run-dir " + quoted(scratch().string()), scratch());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out + r.err, HasSubstr("speed"));
}

TEST(AgentProcessErrors, AScenarioOfAnotherKindIsRefusedByTheRole) {
  const std::string scatter = std::string(COVERNET_TEST_SCENARIO_DIR) + "/small-scatter-two-drones.yaml";
  const CommandResult r = run_program(
      COVERNET_SN_BIN, "--scenario " + quoted(scatter) + " --id sn0 --run-dir " + quoted(scratch().string()),
      scratch());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out + r.err, HasSubstr("is not a sn of this mission"));
}

TEST(AgentProcessErrors, AMissingScenarioFileExitsTwo) {
  const CommandResult r = run_program(
      COVERNET_GROUND_STATION_BIN,
      "--scenario /nonexistent/x.yaml --id ground_station --run-dir " + quoted(scratch().string()),
      scratch());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out + r.err, HasSubstr("/nonexistent/x.yaml"));
}

}  // namespace
}  // namespace covernet::testing
