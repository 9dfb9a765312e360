// `covernet plan-scatter` end to end: a small run writes scatter.csv with the
// documented columns (3 methods x sensors rows), trials.csv and scatter.svg;
// bad flags exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;

std::filesystem::path scratch_dir() { return covernet::testing::scratch_dir("plan-scatter-tests"); }

CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch_dir());
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The default rule is the lattice (docs/scatter.md, "Expectation rules");
// --quadrature alone asks for Gauss-Hermite, as --lattice 0 does, and
// --lattice with --quadrature keeps the lattice.
TEST(PlanScatterCommand, QuadratureAloneSelectsGaussHermiteInsteadOfTheDefaultLattice) {
  const std::string common = "plan-scatter --alpha 0.4,0.4 --sensors 6 --trials 8 --seed 3 --out '";
  const auto run = [&](const std::string& name, const std::string& flags) {
    const auto out = scratch_dir() / name;
    const auto r = run_cli(common + out.string() + "' " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return file_text(out / "trials.csv");
  };
  const std::string by_default = run("default", "");
  const std::string lattice_named = run("lattice-named", "--lattice 144");
  const std::string quadrature_only = run("gh3", "--quadrature 3");
  const std::string gh_explicit = run("gh3-explicit", "--quadrature 3 --lattice 0");
  const std::string both = run("both", "--quadrature 3 --lattice 144");
  EXPECT_EQ(by_default, lattice_named);
  EXPECT_EQ(quadrature_only, gh_explicit);
  EXPECT_EQ(both, by_default);
  EXPECT_NE(quadrature_only, by_default) << "3 x 3 Gauss-Hermite and the lattice picked the same in 8 trials";
  std::filesystem::remove_all(scratch_dir());
}

TEST(PlanScatterCommand, WritesCsvAndSvgAndPrintsTheTable) {
  const auto out = scratch_dir() / "run";
  const auto r =
      run_cli("plan-scatter --alpha 0.3,0.2 --sensors 4 --trials 6 --seed 2 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("trials 6/6"));
  EXPECT_THAT(r.out, HasSubstr("random"));
  // Issue 17: repeated observations are counted, per method, never hidden.
  EXPECT_THAT(
      r.out,
      HasSubstr("trials with a repeated observation (landing kept out of A): smi 0 mi 0 random 0 of 6"));
  std::ifstream csv(out / "scatter.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u + 3u * 4u);
  EXPECT_EQ(lines[0], "method,sensors,mean_cumulative_delta,sem,paired_diff_vs_mi,paired_sem_vs_mi");
  EXPECT_THAT(lines[1], ::testing::StartsWith("smi,1,"));
  EXPECT_THAT(lines[5], ::testing::StartsWith("mi,1,"));
  EXPECT_THAT(lines[9], ::testing::StartsWith("random,1,"));
  // Every trial's cumulative delta, method-major: 3 methods x 6 trials x 4 sensors.
  std::ifstream trials(out / "trials.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(trials, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 3u * 6u * 4u);
  EXPECT_EQ(rows[0], "method,trial,sensors,cumulative_delta");
  EXPECT_THAT(rows[1], ::testing::StartsWith("smi,0,1,"));
  EXPECT_THAT(rows[1 + 6 * 4], ::testing::StartsWith("mi,0,1,"));
  std::ifstream svg(out / "scatter.svg");
  const std::string text{std::istreambuf_iterator<char>(svg), {}};
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr("SMI"));
  std::filesystem::remove_all(scratch_dir());
}

TEST(PlanScatterCommand, BadFlagsExitTwoWithAReason) {
  const std::string out = " --out '" + (scratch_dir() / "bad").string() + "'";
  struct Case {
    std::string args;
    std::string says;
  };
  for (const Case& c :
       {Case{"--alpha 0.3" + out, "two numbers"}, Case{"--alpha 0.3,-1" + out, "alpha"},
        Case{"--sensors 26" + out, "candidates"}, Case{"--trials 0" + out, "trials"},
        Case{"--alpha x,y" + out, "alpha"}, Case{"--lattice 1000" + out, "Fibonacci"},
        Case{"--smi-tolerance 1.5" + out, "tolerance"}, Case{"--smi-tolerance -1" + out, "tolerance"},
        Case{"--smi-local-from 0" + out, "smi-local-from"}}) {
    const auto r = run_cli("plan-scatter " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
  }
  std::filesystem::remove_all(scratch_dir());
}

}  // namespace
