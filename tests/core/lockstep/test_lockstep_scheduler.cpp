// The clock's decisions: which step runs next and which agents take part.
#include "core/lockstep/lockstep_scheduler.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "core/step/agent.hpp"

using namespace covernet::core;

namespace {
std::vector<bool> actives(const LockstepScheduler& s, std::size_t n, std::uint64_t step) {
  std::vector<bool> a;
  for (std::size_t i = 0; i < n; ++i) a.push_back(s.active(i, step));
  return a;
}
}  // namespace

TEST(LockstepScheduler, EveryoneRunsStepZero) {
  LockstepScheduler s(3, 1000, true);
  EXPECT_EQ(actives(s, 3, 0), (std::vector<bool>{true, true, true}));
}

TEST(LockstepScheduler, JumpsToTheEarliestNextEvent) {
  LockstepScheduler s(3, 1000, true);
  s.report(0, 40, false);
  s.report(1, 25, false);
  s.report(2, kNoEvent, true);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(25));
  EXPECT_EQ(actives(s, 3, 25), (std::vector<bool>{false, true, false}));
  // Agent 1 runs and wakes again later than agent 0; agents 0 and 2 keep their reports.
  s.report(1, 60, false);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(40));
  EXPECT_EQ(actives(s, 3, 40), (std::vector<bool>{true, false, false}));
  s.report(0, 60, false);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(60));
  EXPECT_EQ(actives(s, 3, 60), (std::vector<bool>{true, true, false}));
}

TEST(LockstepScheduler, NeverGoesBackwardsOrStandsStill) {
  LockstepScheduler s(2, 1000, true);
  s.report(0, 10, false);
  s.report(1, 10, false);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(10));
  s.report(0, 3, false);  // an event in the past still means "the next step"
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(11));
  EXPECT_TRUE(s.active(0, 11));
}

TEST(LockstepScheduler, MessagesForceTheNextStep) {
  LockstepScheduler s(3, 1000, true);
  s.report(0, 500, false);
  s.report(1, 500, false);
  s.report(2, 500, false);
  s.deliver(2, 3);
  s.deliver(2, 1);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(1));
  EXPECT_EQ(s.inbox(2), 4u);
  EXPECT_EQ(s.inbox(0), 0u);
  EXPECT_EQ(actives(s, 3, 1), (std::vector<bool>{false, false, true}));
  // The mail was consumed: with nothing new sent, time jumps again.
  s.report(2, 500, false);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(500));
  EXPECT_EQ(s.inbox(2), 0u);
  EXPECT_EQ(actives(s, 3, 500), (std::vector<bool>{true, true, true}));
}

TEST(LockstepScheduler, EndsWhenAllFinishedAndNothingSent) {
  LockstepScheduler s(2, 1000, true);
  s.report(0, kNoEvent, true);
  s.report(1, kNoEvent, true);
  s.deliver(1, 1);  // still in flight: one more step
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(1));
  EXPECT_EQ(actives(s, 2, 1), (std::vector<bool>{false, true}));
  s.report(1, kNoEvent, true);
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_FALSE(s.reached_limit());
}

TEST(LockstepScheduler, UnfinishedAgentKeepsTheMissionGoing) {
  LockstepScheduler s(2, 1000, true);
  s.report(0, kNoEvent, true);
  s.report(1, 7, false);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(7));
  s.report(1, kNoEvent, true);
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_FALSE(s.reached_limit());
}

TEST(LockstepScheduler, StopsAtTheTimeLimit) {
  LockstepScheduler s(2, 100, true);
  s.report(0, 100, false);
  s.report(1, kNoEvent, true);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(100));  // the limit step itself runs
  s.report(0, 150, false);
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_TRUE(s.reached_limit());
}

TEST(LockstepScheduler, NoEventWhileUnfinishedRunsIntoTheLimit) {
  LockstepScheduler s(1, 50, true);
  s.report(0, kNoEvent, false);  // e.g. data held behind a link that never comes back
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_TRUE(s.reached_limit());
}

TEST(LockstepScheduler, MailAtTheLimitStillStops) {
  LockstepScheduler s(1, 0, true);
  s.report(0, kNoEvent, true);
  s.deliver(0, 1);
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_TRUE(s.reached_limit());
}

TEST(LockstepScheduler, WithoutSkippingEveryAgentRunsEveryStep) {
  LockstepScheduler s(3, 5, false);
  std::uint64_t step = 0;
  std::vector<std::uint64_t> steps{0};
  for (;;) {
    EXPECT_EQ(actives(s, 3, step), (std::vector<bool>{true, true, true})) << "step " << step;
    s.report(0, 1000, false);
    s.report(1, kNoEvent, true);
    s.report(2, kNoEvent, true);
    const std::optional<std::uint64_t> next = s.next_step();
    if (!next) break;
    step = *next;
    steps.push_back(step);
  }
  EXPECT_EQ(steps, (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(s.reached_limit());
}

TEST(LockstepScheduler, WithoutSkippingItStillEndsWhenDone) {
  LockstepScheduler s(2, 1000, false);
  s.report(0, 900, false);
  s.report(1, kNoEvent, true);
  ASSERT_EQ(s.next_step(), std::optional<std::uint64_t>(1));
  s.report(0, kNoEvent, true);
  EXPECT_EQ(s.next_step(), std::nullopt);
  EXPECT_FALSE(s.reached_limit());
}
