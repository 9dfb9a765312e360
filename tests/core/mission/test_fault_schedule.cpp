// FaultSchedule: which fault actions fall due before which clock step.
#include "core/mission/fault_schedule.hpp"

#include <gtest/gtest.h>

using namespace covernet::core;

namespace {
Fault kill(std::string target, double at, double restart_after) {
  return {FaultAction::kill, std::move(target), at, restart_after};
}
Fault freeze(std::string target, double at, double duration) {
  return {FaultAction::freeze, std::move(target), at, duration};
}
}  // namespace

TEST(FaultSchedule, StartsAndEndsAtTheStepsCoveringTheTimes) {
  FaultSchedule s({kill("gn0", 10.0, 5.0)}, 0.5);
  EXPECT_EQ(s.start_step(0), 20u);
  EXPECT_EQ(s.end_step(0), 30u);
  EXPECT_TRUE(s.due(19, {}).empty());
  EXPECT_EQ(s.due(20, {}), (std::vector<FaultStep>{{FaultEvent::kill, "gn0", 0}}));
  EXPECT_TRUE(s.due(29, {}).empty());
  EXPECT_EQ(s.due(30, {}), (std::vector<FaultStep>{{FaultEvent::restart, "gn0", 0}}));
  EXPECT_TRUE(s.due(31, {}).empty());
  EXPECT_TRUE(s.finish().empty());
  EXPECT_TRUE(s.never_started().empty());
}

TEST(FaultSchedule, TimesBetweenStepsRoundUp) {
  FaultSchedule s({freeze("sn0", 10.2, 1.0)}, 0.5);
  EXPECT_EQ(s.start_step(0), 21u);  // 10.5 s
  EXPECT_EQ(s.end_step(0), 23u);    // 11.2 -> 11.5 s
}

TEST(FaultSchedule, SkippedStepsApplyAtTheNextIssuedOne) {
  FaultSchedule s({kill("gateway", 10.0, 5.0), freeze("gateway", 20.0, 1.0)}, 1.0);
  // The clock jumped from step 3 to step 50: both windows passed, in order.
  EXPECT_TRUE(s.due(3, {}).empty());
  EXPECT_EQ(s.due(50, {}), (std::vector<FaultStep>{{FaultEvent::kill, "gateway", 0},
                                                   {FaultEvent::restart, "gateway", 0},
                                                   {FaultEvent::freeze, "gateway", 1},
                                                   {FaultEvent::thaw, "gateway", 1}}));
}

TEST(FaultSchedule, ANeededTargetEndsItsFaultEarly) {
  FaultSchedule s({kill("gn0", 10.0, 100.0), kill("sn1", 10.0, 100.0)}, 1.0);
  EXPECT_EQ(s.due(10, {"sn0"}),
            (std::vector<FaultStep>{{FaultEvent::kill, "gn0", 0}, {FaultEvent::kill, "sn1", 1}}));
  EXPECT_TRUE(s.due(11, {"sn0", "gateway"}).empty());
  EXPECT_EQ(s.due(12, {"gn0"}), (std::vector<FaultStep>{{FaultEvent::restart, "gn0", 0}}));
  // Killed and needed at once: restarted before the same step.
  FaultSchedule t({kill("gn0", 10.0, 100.0)}, 1.0);
  EXPECT_EQ(t.due(10, {"gn0"}),
            (std::vector<FaultStep>{{FaultEvent::kill, "gn0", 0}, {FaultEvent::restart, "gn0", 0}}));
}

TEST(FaultSchedule, FinishEndsWhatIsInProgressAndReportsWhatNeverStarted) {
  FaultSchedule s({freeze("gateway", 5.0, 100.0), kill("gn0", 500.0, 1.0)}, 1.0);
  EXPECT_EQ(s.due(6, {}).size(), 1u);
  EXPECT_EQ(s.finish(), (std::vector<FaultStep>{{FaultEvent::thaw, "gateway", 0}}));
  EXPECT_EQ(s.never_started(), (std::vector<std::size_t>{1}));
  EXPECT_TRUE(s.finish().empty());
}

TEST(FaultSchedule, ZeroLengthKillRestartsAtOnce) {
  FaultSchedule s({kill("ground_station", 3.0, 0.0)}, 1.0);
  EXPECT_EQ(s.due(3, {}), (std::vector<FaultStep>{{FaultEvent::kill, "ground_station", 0},
                                                  {FaultEvent::restart, "ground_station", 0}}));
}
