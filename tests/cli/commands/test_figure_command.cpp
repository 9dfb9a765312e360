// `covernet figure area` end to end: the nine area missions give three
// figures, a threshold table with nine rows and one run folder per scenario;
// a missing scenario folder exits 2 naming the path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;
using covernet::testing::quoted;

std::filesystem::path scratch_dir() { return covernet::testing::scratch_dir("figure-tests"); }

CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch_dir());
}

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch_dir()));

}  // namespace

TEST(FigureCommand, AreaWritesFiguresTableAndRunFolders) {
  const auto out = scratch_dir() / "area";
  // The default scenario folder is found next to the binary (build/bin/../../deploy/scenarios).
  const CommandResult run = run_cli("figure area --out " + quoted(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("[9/9] area-bfs-fixed"));
  EXPECT_THAT(run.out, HasSubstr("shape    21 of 21 claims"));

  for (const char* file :
       {"area-full.svg", "area-mobile.svg", "area-fixed.svg", "area-thresholds.csv", "area-thresholds.md"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  const auto svg = lines(out / "area-full.svg");
  ASSERT_FALSE(svg.empty());
  std::string svg_text;
  for (const auto& l : svg) svg_text += l + "\n";
  EXPECT_THAT(svg_text, HasSubstr("MSCR, full-connected fixed GN"));
  EXPECT_THAT(svg_text, HasSubstr("Eddy-sweep"));

  const auto csv = lines(out / "area-thresholds.csv");
  ASSERT_EQ(csv.size(), 10u);  // header + 9 rows
  EXPECT_EQ(csv[0], "mode,policy,t_mscr_0.5,t_mscr_0.85,t_mscr_1.0,generated,delivered");
  EXPECT_THAT(csv[1], HasSubstr("full_fixed,xy_sweep,"));
  EXPECT_THAT(csv[9], HasSubstr("fixed_intermittent,bfs,"));

  for (const char* policy : {"xy", "eddy", "bfs"}) {
    for (const char* mode : {"full", "mobile", "fixed"}) {
      const auto folder = out / (std::string("area-") + policy + "-" + mode);
      for (const char* file : {"summary.json", "mscr.csv", "mscr.svg"}) {
        EXPECT_TRUE(std::filesystem::is_regular_file(folder / file)) << folder / file;
      }
    }
  }
}

TEST(FigureCommand, ExplicitScenariosDirIsUsed) {
  const auto out = scratch_dir() / "explicit";
  const CommandResult run = run_cli("figure area --out " + quoted(out.string()) + " --scenarios-dir " +
                                    quoted(COVERNET_SCENARIO_DIR));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(lines(out / "area-thresholds.csv").size(), 10u);
}

TEST(FigureCommand, MissingScenarioFolderExitsTwoNamingIt) {
  const CommandResult run = run_cli("figure area --out " + quoted((scratch_dir() / "x").string()) +
                                    " --scenarios-dir /nonexistent/covernet/scenarios");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("scenario folder not found: /nonexistent/covernet/scenarios"));
}

TEST(FigureCommand, FolderWithoutTheNineExitsTwoNamingTheFile) {
  const auto empty = scratch_dir() / "empty-scenarios";
  std::filesystem::create_directories(empty);
  const CommandResult run = run_cli("figure area --out " + quoted((scratch_dir() / "y").string()) +
                                    " --scenarios-dir " + quoted(empty.string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr((empty / "area-xy-full.yaml").string()));
}

TEST(FigureCommand, UsageErrorsExitTwo) {
  EXPECT_EQ(run_cli("figure").exit_code, 2);
  EXPECT_EQ(run_cli("figure area").exit_code, 2);
  EXPECT_EQ(run_cli("figure bogus --out x").exit_code, 2);
}
