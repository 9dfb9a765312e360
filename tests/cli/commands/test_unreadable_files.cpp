// Every command that takes a file says "cannot read FILE: permission denied"
// (exit 2) when the file exists but cannot be read, instead of "does not
// exist" or a parse error. Root ignores permission bits, so as root the
// commands run with CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH dropped (setpriv):
// then a mode-000 file is unreadable for them too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "covernet_runner.hpp"

using covernet::testing::CommandResult;
using covernet::testing::quoted;
using ::testing::HasSubstr;

namespace {
namespace fs = std::filesystem;

fs::path scratch() { return covernet::testing::scratch_dir("unreadable-tests"); }
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch()));

// PROGRAM ARGS as a caller without the right to read other people's files.
CommandResult run_unprivileged(const fs::path& program, const std::string& args) {
  if (::geteuid() != 0) return covernet::testing::run_program(program.string(), args, scratch());
  return covernet::testing::run_program(
      "setpriv",
      "--inh-caps=-dac_override,-dac_read_search --bounding-set=-dac_override,-dac_read_search " +
          quoted(program.string()) + " " + args,
      scratch());
}

CommandResult run_cli(const std::string& args) { return run_unprivileged(COVERNET_BIN, args); }

// A copy of SOURCE in the scratch folder (under NAME) that nobody may read.
fs::path unreadable_copy(const fs::path& source, const std::string& name) {
  const fs::path copy = scratch() / name;
  fs::copy_file(source, copy, fs::copy_options::overwrite_existing);
  fs::permissions(copy, fs::perms::none);
  return copy;
}

std::string denied(const fs::path& file) { return "cannot read " + file.string() + ": permission denied"; }

const fs::path kTestScenarios = COVERNET_TEST_SCENARIO_DIR;
const fs::path kScenarios = COVERNET_SCENARIO_DIR;

// The check itself must be able to fail: the same command on a readable copy
// gets past the file.
TEST(UnreadableFiles, AReadableCopyIsAccepted) {
  const fs::path readable = scratch() / "readable.yaml";
  fs::copy_file(kScenarios / "seed000-fig1.yaml", readable, fs::copy_options::overwrite_existing);
  const CommandResult r = run_cli("coverage " + quoted(readable.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("cannot read")));
}

TEST(UnreadableFiles, EveryScenarioCommandSaysPermissionDenied) {
  const fs::path area = unreadable_copy(kTestScenarios / "small-bfs-mobile.yaml", "area.yaml");
  const fs::path camera = unreadable_copy(kScenarios / "seed000-fig1.yaml", "camera.yaml");
  const std::string out = " --out " + quoted((scratch() / "out").string());
  for (const std::string& command :
       {"coverage " + quoted(camera.string()), "sim " + quoted(area.string()) + out,
        "run " + quoted(area.string()) + out,
        "experiment " + quoted(area.string()) + " --engine sim --sweep links.sn_gn.loss=0,0.4" + out}) {
    const CommandResult r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    const fs::path file = command.starts_with("coverage") ? camera : area;
    EXPECT_THAT(r.err, HasSubstr(denied(file))) << command;
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("does not exist"))) << command;
  }
}

TEST(UnreadableFiles, AFileInAFolderThatCannotBeSearchedIsNotMissing) {
  const fs::path folder = scratch() / "private";
  fs::create_directories(folder);
  const fs::path scenario = folder / "area.yaml";
  fs::copy_file(kTestScenarios / "small-bfs-mobile.yaml", scenario, fs::copy_options::overwrite_existing);
  fs::permissions(folder, fs::perms::none);
  const CommandResult r =
      run_cli("sim " + quoted(scenario.string()) + " --out " + quoted((scratch() / "out").string()));
  fs::permissions(folder, fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(denied(scenario)));
}

TEST(UnreadableFiles, PlanRopesPointsSayPermissionDenied) {
  const fs::path points = unreadable_copy(kTestScenarios / "small-ropeway-points.csv", "points.csv");
  const CommandResult r = run_cli("plan-ropes " + quoted(points.string()) + " --out " +
                                  quoted((scratch() / "plan.json").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(denied(points)));
}

// A file the scenario names (the ropeway map's points) is read later, while
// the scenario is loaded: the same words, naming that file.
TEST(UnreadableFiles, AFileTheScenarioNamesSaysPermissionDenied) {
  const fs::path dir = scratch() / "ropeway";
  fs::create_directories(dir);
  fs::copy_file(kTestScenarios / "small-ropeway.yaml", dir / "small-ropeway.yaml",
                fs::copy_options::overwrite_existing);
  const fs::path points = dir / "small-ropeway-points.csv";
  fs::copy_file(kTestScenarios / "small-ropeway-points.csv", points, fs::copy_options::overwrite_existing);
  fs::permissions(points, fs::perms::none);
  const CommandResult r = run_cli("sim " + quoted((dir / "small-ropeway.yaml").string()) + " --out " +
                                  quoted((scratch() / "ropeway-out").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(denied(points)));
}

TEST(UnreadableFiles, ReplaySaysPermissionDeniedForTheEventLog) {
  const fs::path run = scratch() / "run";
  fs::create_directories(run / "dashboard");
  const fs::path log = run / "dashboard" / "events.jsonl";
  std::ofstream(log) << "{\"seq\":1,\"kind\":\"end\",\"t\":0}\n";
  fs::permissions(log, fs::perms::none);
  const CommandResult r = run_cli("replay " + quoted(run.string()) + " --http 127.0.0.1:0 --for 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(denied(log)));
}

TEST(UnreadableFiles, AnAgentProcessSaysPermissionDenied) {
  const fs::path area = unreadable_copy(kTestScenarios / "small-bfs-mobile.yaml", "agent.yaml");
  const fs::path sn = fs::path(COVERNET_BIN).parent_path() / "covernet-sn";
  const CommandResult r =
      run_unprivileged(sn, "--scenario " + quoted(area.string()) + " --id sn0 --run-dir " +
                               quoted((scratch() / "agent").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(denied(area)));
}

}  // namespace
