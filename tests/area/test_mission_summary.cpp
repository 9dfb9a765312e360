// The area summary: what summary.json says of a run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "area/mission_summary.hpp"

namespace fs = std::filesystem;

// Why #1: the gateway's wiped store once gave "generated 1023, delivered 1364".
TEST(MissionSummary, MoreDeliveredThanGeneratedIsAnExplainedError) {
  covernet::core::MissionSummary s;
  s.generated = 1023;
  s.delivered = 1364;
  const std::string why = covernet::core::summary_contradiction(s);
  EXPECT_THAT(why, ::testing::HasSubstr("delivered 1364 > generated 1023"));
  s.error = why;
  const nlohmann::json j = covernet::core::to_json(s);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["error"], why);
}

TEST(MissionSummary, AConsistentSummaryHasNoError) {
  covernet::core::MissionSummary s;
  s.generated = 10;
  s.delivered = 10;
  EXPECT_EQ(covernet::core::summary_contradiction(s), "");
  EXPECT_FALSE(covernet::core::to_json(s).contains("error"));
}

namespace {
covernet::core::RunEnd realtime_end() {
  covernet::core::RunEnd end;
  end.mode = "realtime";
  end.processes = 7;
  end.sim_end = 12.5;
  end.steps_executed = 25;
  end.reached_time_limit = true;
  end.wall_s = 3.25;
  end.schedule_lag = covernet::core::ScheduleLagSummary{25, 0.5, 0.001, 0.002, 0.003};
  return end;
}
}  // namespace

// The run-end keys come from RunEndFields, the same in every kind's summary.json.
TEST(MissionSummary, StampsTheRunEndAndWritesItsKeys) {
  covernet::core::MissionSummary summary;
  covernet::core::stamp_run_end(summary, realtime_end());
  const nlohmann::json j = covernet::core::to_json(summary);
  EXPECT_EQ(j.at("mode"), "realtime");
  EXPECT_EQ(j.at("processes"), 7u);
  EXPECT_EQ(j.at("sim_end"), 12.5);
  EXPECT_EQ(j.at("steps_executed"), 25u);
  EXPECT_EQ(j.at("reached_time_limit"), true);
  EXPECT_EQ(j.at("wall_s"), 3.25);
  EXPECT_EQ(j.at("schedule_lag").at("steps"), 25u);
  EXPECT_TRUE(summary.agents.empty()) << "the agents come from summarizing, not from the run end";

  covernet::core::MissionSummary sim;
  EXPECT_FALSE(covernet::core::to_json(sim).contains("schedule_lag")) << "real time only";
}

TEST(MissionSummary, ClosingLinesSayTheTimeAndInRealTimeThePace) {
  EXPECT_EQ(covernet::core::run_end_lines(realtime_end()),
            "time     sim end 12.5 s, 25 steps executed, wall 3.25 s (stopped at time.limit)\n"
            "pace     step lag p50 1.0 ms, p99 2.0 ms, max 3.0 ms (a step is 500.0 ms): kept up\n");
  covernet::core::RunEnd sim;
  sim.sim_end = 1.0;
  EXPECT_EQ(covernet::core::run_end_lines(sim), "time     sim end 1.0 s, 0 steps executed, wall 0.00 s\n");
}
