// The lockstep clock's step barrier, without a bus: which step reports it
// waits for and what each arriving report means.

#include "dds/step_barrier.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dds/lockstep_agent_host.hpp"

namespace dds = covernet::dds;
namespace msg = covernet::msg;

namespace {

using Report = dds::StepBarrier::Report;

msg::StepDone report(const std::string& source, std::uint64_t step) {
  msg::StepDone d;
  d.source(source);
  d.step(step);
  return d;
}

const std::vector<std::string> kAgents{"sn0", "gn", "gateway"};

TEST(StepBarrier, CompletesWhenEveryActiveAgentReportedTheCurrentStep) {
  dds::StepBarrier barrier(kAgents, true);
  barrier.open(7, {"sn0", "gn"});
  EXPECT_FALSE(barrier.complete());
  EXPECT_EQ(barrier.admit(report("gn", 7)), Report::awaited);
  EXPECT_FALSE(barrier.complete());
  EXPECT_EQ(barrier.admit(report("sn0", 7)), Report::awaited);
  EXPECT_TRUE(barrier.complete());
}

TEST(StepBarrier, ARepeatedReportCarriesCountersButIsNotAwaitedTwice) {
  dds::StepBarrier barrier(kAgents, true);
  barrier.open(7, {"sn0", "gn"});
  EXPECT_EQ(barrier.admit(report("gn", 7)), Report::awaited);
  EXPECT_EQ(barrier.admit(report("gn", 7)), Report::counters);
  EXPECT_EQ(barrier.admit(report("gateway", 7)), Report::counters) << "not active in this step";
  EXPECT_EQ(barrier.waiting().size(), 1u);
}

TEST(StepBarrier, LockstepIgnoresReportsOfOtherStepsAndRealTimeKeepsTheirCounters) {
  dds::StepBarrier lockstep(kAgents, true);
  lockstep.open(7, {"sn0"});
  EXPECT_EQ(lockstep.admit(report("sn0", 6)), Report::other_step) << "a restarted agent's re-report";
  dds::StepBarrier realtime(kAgents, false);
  realtime.open(7, {"sn0"});
  EXPECT_EQ(realtime.admit(report("sn0", 6)), Report::counters) << "a late report of a step already past";
  EXPECT_FALSE(realtime.complete());
}

TEST(StepBarrier, AReadyReportMidMissionIsARestartAndAStrangerIsUnknown) {
  dds::StepBarrier barrier(kAgents, true);
  barrier.open(7, {"sn0"});
  EXPECT_EQ(barrier.admit(report("sn0", dds::kReadyStep)), Report::restarted);
  EXPECT_EQ(barrier.admit(report("intruder", 7)), Report::unknown);
  EXPECT_FALSE(barrier.complete());
}

TEST(StepBarrier, OpeningTheNextStepForgetsTheLastOnesWaiters) {
  dds::StepBarrier barrier(kAgents, true);
  barrier.open(7, {"sn0", "gn"});
  barrier.open(9, {"gateway"});
  EXPECT_EQ(barrier.step(), 9u);
  EXPECT_EQ(barrier.waiting().size(), 1u);
  EXPECT_EQ(barrier.admit(report("sn0", 9)), Report::counters);
  EXPECT_EQ(barrier.index_of("gateway").value_or(99), 2u);
  EXPECT_FALSE(barrier.index_of("intruder").has_value());
}

}  // namespace
