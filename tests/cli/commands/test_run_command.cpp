// `covernet run` front door: what it refuses before any process or DDS
// participant starts. Runs themselves are checked by tests/integration.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {
std::filesystem::path scratch() { return covernet::testing::scratch_dir("run-tests"); }
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch()));
const std::string kScenario = std::string(COVERNET_TEST_SCENARIO_DIR) + "/small-bfs-mobile.yaml";

// `covernet run` with `env_assignment` (NAME=VALUE) in its environment.
covernet::testing::CommandResult run_with_env(const std::string& env_assignment, const std::string& args) {
  return covernet::testing::run_program(
      "/usr/bin/env", env_assignment + " " + covernet::testing::quoted(COVERNET_BIN) + " run " + args,
      scratch());
}
}  // namespace

TEST(RunCommand, ADomainFromTheEnvironmentOutOfRangeIsBadInputAndStartsNothing) {
  const auto out = scratch() / "bad-domain";
  const auto r = run_with_env("COVERNET_DOMAIN=999", covernet::testing::quoted(kScenario) + " --out " +
                                                         covernet::testing::quoted(out.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("$COVERNET_DOMAIN='999' is not a domain id in [0, 232]"));
  EXPECT_FALSE(std::filesystem::exists(out)) << "a refused run must not create its folder";
}

TEST(RunCommand, ADomainFlagOutOfRangeIsBadInput) {
  const auto r =
      run_with_env("COVERNET_DOMAIN=3", covernet::testing::quoted(kScenario) + " --domain 300 --out " +
                                            covernet::testing::quoted((scratch() / "x").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--domain"));
}
