// Hostile but fair inputs (issue "Why" list): each is refused with exit 2 and
// a message naming the input, or fails loudly; nothing outside --out changes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

namespace {
fs::path scratch() { return covernet::testing::scratch_dir("hostile-tests"); }
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch()));
const std::string kScenario = std::string(COVERNET_TEST_SCENARIO_DIR) + "/small-bfs-mobile.yaml";

covernet::testing::CommandResult cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch());
}
std::string q(const fs::path& p) { return covernet::testing::quoted(p.string()); }

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = scratch() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}
}  // namespace

// Why #2: `sim --out DIR` silently deleted what DIR held.
TEST(HostileInputs, SimRefusesAnExistingRunFolderUnlessForced) {
  const fs::path out = scratch() / "sim-existing";
  ASSERT_EQ(cli("sim " + q(kScenario) + " --out " + q(out) + " -q").exit_code, 0);
  fs::create_directories(out / "logs");
  std::ofstream(out / "logs" / "keep.txt") << "mine";
  const auto refused = cli("sim " + q(kScenario) + " --out " + q(out) + " -q");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr(out.string() + ": exists and is not empty; pass --force"));
  EXPECT_TRUE(fs::exists(out / "logs" / "keep.txt"));
  const auto forced = cli("sim " + q(kScenario) + " --out " + q(out) + " -q --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out / "logs" / "keep.txt")) << "--force replaces the folder whole";
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST(HostileInputs, RunRefusesAnExistingFolderBeforeStartingAnything) {
  const fs::path out = scratch() / "run-existing";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  const auto r = cli("run " + q(kScenario) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("pass --force"));
  EXPECT_FALSE(fs::exists(out / "logs"));
  const auto forced = cli("run " + q(kScenario) + " --out " + q(out) + " -q --force");
  EXPECT_EQ(forced.exit_code, 2);
  EXPECT_THAT(forced.err, HasSubstr("not a covernet run folder"));
  EXPECT_EQ(text_of(out / "notes.txt"), "mine");
}

// Why #2: a sweep value became a path and overwrote a file beside --out.
TEST(HostileInputs, ASweepValueNeverLeadsOutOfTheExperimentFolder) {
  const fs::path base = scratch() / "traversal";
  fs::create_directories(base / "victim");
  std::ofstream(base / "victim" / "summary.json") << "precious";
  const fs::path out = base / "a" / "b" / "out";
  const auto r = cli("experiment " + q(kScenario) +
                     " --engine sim -q --sweep 'description=x/../../../../victim' --out " + q(out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(text_of(base / "victim" / "summary.json"), "precious");
  EXPECT_TRUE(fs::exists(out / "description=x_.._.._.._.._victim" / "0" / "summary.json"));
}

// Why #5: `--out` at a file gave "filesystem error: ...".
TEST(HostileInputs, OutAtAFileIsBadInput) {
  const fs::path file = write_file("a-file", "x");
  const auto r = cli("sim " + q(kScenario) + " --out " + q(file) + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ": exists and is not a folder"));
  const auto proc = cli("sim " + q(kScenario) + " --out /proc/covernet-test -q");
  EXPECT_EQ(proc.exit_code, 2);
  EXPECT_THAT(proc.err, HasSubstr("/proc/covernet-test: cannot create it"));
}

// Why #4: duplicate keys, the first silently winning.
TEST(HostileInputs, ADuplicateKeyIsBadInputNamingBothLines) {
  const fs::path scenario = write_file("dup.yaml", text_of(kScenario) + "\nseed: 5\nseed: 6\n");
  const auto r = cli("sim " + q(scenario) + " --out " + q(scratch() / "dup") + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("duplicate key"));
  EXPECT_THAT(r.err, HasSubstr(scenario.string()));
}

// Why #3: `/dev/zero` as a scenario was read without bound.
TEST(HostileInputs, AnEndlessScenarioIsRefused) {
  const auto r = cli("sim /dev/zero --out " + q(scratch() / "zero") + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/dev/zero"));
  EXPECT_THAT(r.err, HasSubstr("larger than 16 MiB"));
}

// Why #3: `plan-ropes ... --out /dev/full` said "wrote /dev/full" and exited 0.
TEST(HostileInputs, AnUnwritableOutputIsAnErrorNeverWrote) {
  const fs::path points = write_file("points.csv", "x,y\n0,0\n5,0\n0,5\n");
  const auto r = cli("plan-ropes " + q(points) + " --out /dev/full");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.out, Not(HasSubstr("wrote")));
  EXPECT_THAT(r.err, HasSubstr("/dev/full"));
}

// Why #5: `--sweep 'sn=[1'` printed yaml-cpp's text.
TEST(HostileInputs, AMalformedSweepValueIsBadInputNamingTheKey) {
  const auto r =
      cli("experiment " + q(kScenario) + " --engine sim -q --sweep 'sn=[1' --out " + q(scratch() / "sw"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--sweep sn: value '[1' is not valid YAML"));
}

// Why #5: `run --http 999.1.1.1:80` started 7 processes, then failed in a log.
TEST(HostileInputs, ABadDashboardAddressIsRefusedBeforeAnyProcess) {
  const fs::path out = scratch() / "http";
  const auto r = cli("run " + q(kScenario) + " --http 999.1.1.1:80 --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("999.1.1.1"));
  EXPECT_FALSE(fs::exists(out / "logs"));
}

// Why #3: two points 1e7 m apart made 1,000,002 ropes and a 190 MB plan (now
// beyond the +-1000 km coordinate bound); 1800 km apart is within it but
// still far more ropes than the plan bound.
TEST(HostileInputs, AMapSpanningThousandsOfKilometresIsRefusedWithTheBound) {
  const fs::path points = write_file("far.csv", "x,y\n-900000,0\n900000,0\n");
  const auto r = cli("plan-ropes " + q(points) + " --out " + q(scratch() / "far.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("more than the 100000 this command plans"));
  EXPECT_FALSE(fs::exists(scratch() / "far.json"));
}

// Why #3: points at +-1e308 hung with no output.
TEST(HostileInputs, PointsAtTheEndOfTheDoublesAreRefused) {
  const fs::path points = write_file("huge.csv", "x,y\n-1e308,0\n1e308,0\n");
  const auto r = cli("plan-ropes " + q(points) + " --out " + q(scratch() / "huge.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("huge.csv: a point at (-1e+308, 0, 0) is beyond +-1000 km"));
}

// Why #3 and #5: --trials 1e9 allocated everything up front; --grid 100 was
// std::bad_alloc; --grid 10 "IncrementalCholesky: ...", all exit 1.
TEST(HostileInputs, ScatterWorkBeyondItsBoundsIsBadInput) {
  const auto trials = cli("plan-scatter --trials 1000000000 --out " + q(scratch() / "sc"));
  EXPECT_EQ(trials.exit_code, 2);
  EXPECT_THAT(trials.err, HasSubstr("--trials 1000000000 exceeds 100000"));
  const auto grid = cli("plan-scatter --grid 100 --out " + q(scratch() / "sc"));
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_THAT(grid.err, HasSubstr("--grid 100 exceeds 20"));
  const auto alpha = cli("plan-scatter --alpha 1e308,1e308 --trials 2 --out " + q(scratch() / "sc"));
  EXPECT_EQ(alpha.exit_code, 2);
  EXPECT_THAT(alpha.err, HasSubstr("--alpha"));
  EXPECT_THAT(alpha.err, Not(HasSubstr("IncrementalCholesky")));
}

// Why #6: `sim` printed no progress at all; now the same line as `run`, and -q silences it.
TEST(HostileInputs, SimShowsTheProgressLineUnlessQuiet) {
  const auto loud = cli("sim " + q(kScenario) + " --out " + q(scratch() / "loud"));
  EXPECT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_THAT(loud.err, ::testing::ContainsRegex(
                            "t = +[0-9.]+ s   MSCR [0-9.]+   delivered +[0-9]+ / +[0-9]+ +[0-9]+ steps/s"));
  const auto quiet = cli("sim " + q(kScenario) + " --out " + q(scratch() / "quiet") + " -q");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_THAT(quiet.err, Not(HasSubstr("steps/s")));
}

// Why #5: `--out` under /proc gave "filesystem error: ..." with exit 1.
TEST(HostileInputs, PlanScatterOutWhereNoFolderCanBeIsBadInputNamingIt) {
  const auto r = cli("plan-scatter --trials 2 --out /proc/covernet-test");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out /proc/covernet-test: cannot create it"));
  EXPECT_THAT(r.err, Not(HasSubstr("filesystem error")));
}
