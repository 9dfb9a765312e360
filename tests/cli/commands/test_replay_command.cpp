// `covernet replay` front door: what it refuses (no DDS needed). Serving a
// recorded run is checked against a real one by the dashboard_api and
// dashboard_e2e_browser integration tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {
std::filesystem::path scratch() { return covernet::testing::scratch_dir("replay-tests"); }
covernet::testing::CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch());
}
std::filesystem::path run_folder(const std::string& name, const std::string& log) {
  const auto dir = scratch() / name;
  std::filesystem::create_directories(dir / "dashboard");
  std::ofstream(dir / "dashboard" / "events.jsonl") << log;
  return dir;
}
}  // namespace

TEST(ReplayCommand, AFolderWithoutAnEventLogIsBadInput) {
  const auto r = run_cli("replay '" + (scratch() / "nothing-here").string() + "' --for 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("dashboard/events.jsonl not found"));
}

TEST(ReplayCommand, ACorruptEventLogNamesTheLine) {
  const auto dir = run_folder(
      "corrupt", "{\"seq\":1,\"kind\":\"end\",\"t\":0}\n{\"seq\":2}\n{\"seq\":3,\"kind\":\"end\",\"t\":1}\n");
  const auto r = run_cli("replay '" + dir.string() + "' --http 127.0.0.1:0 --for 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("events.jsonl:2: not a dashboard event: 'kind' missing"));
}

TEST(ReplayCommand, ABadAddressIsBadInput) {
  const auto dir = run_folder("good", "{\"seq\":1,\"kind\":\"end\",\"t\":0}\n");
  const auto r = run_cli("replay '" + dir.string() + "' --http nowhere --for 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("ADDR:PORT expected"));
}

TEST(ReplayCommand, ServesAGoodLogAndStopsWhenTold) {
  const auto dir = run_folder("serves", "{\"seq\":1,\"kind\":\"end\",\"t\":0}\n");
  const auto r = run_cli("replay '" + dir.string() + "' --http 127.0.0.1:0 --for 0.2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out,
              ::testing::MatchesRegex("covernet replay: dashboard at http://127\\.0\\.0\\.1:[0-9]+/\n"));
  EXPECT_THAT(r.err, HasSubstr("1 events from"));
}

// Why #6: a half-truncated events.jsonl was replayed without a word.
TEST(ReplayCommand, ATornLastLineIsReplayedUpToItWithANote) {
  const auto dir = run_folder("torn", "{\"seq\":1,\"kind\":\"end\",\"t\":0}\n{\"seq\":2,\"kind\":\"en");
  const auto r = run_cli("replay '" + dir.string() + "' --http 127.0.0.1:0 --for 0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("events.jsonl:2: the last line is cut short"));
  EXPECT_THAT(r.err, HasSubstr("1 events from"));
}

// `covernet sim --event-log` records what the station's dashboard would show;
// replay serves it like a distributed run's.
TEST(ReplayCommand, ServesWhatSimRecordedWithEventLog) {
  const auto out = scratch() / "sim-log";
  std::filesystem::remove_all(out);
  const auto sim = run_cli("sim '" COVERNET_TEST_SCENARIO_DIR "/small-bfs-mobile.yaml' --out '" +
                           out.string() + "' --event-log -q");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ASSERT_TRUE(std::filesystem::exists(out / "dashboard" / "events.jsonl"));
  const auto r = run_cli("replay '" + out.string() + "' --http 127.0.0.1:0 --for 0.2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::MatchesRegex("(.|\n)*[0-9]+ events from(.|\n)*"));
}

TEST(ReplayCommand, SimRefusesEventLogForAKindThatRecordsNone) {
  const auto out = scratch() / "sim-no-log";
  std::filesystem::remove_all(out);
  const auto r = run_cli("sim '" COVERNET_SCENARIO_DIR "/ropeway-map1.yaml' --out '" + out.string() +
                         "' --event-log -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--event-log: only area missions"));
  EXPECT_FALSE(std::filesystem::exists(out)) << "refused before the run folder is made";
}
