// The end of a real-time mission: all agents finished over a common step
// range, late and skipped reports, re-reports after a restart, lost agents.
#include "core/lockstep/realtime_completion.hpp"

#include <gtest/gtest.h>

using namespace covernet::core;

TEST(RealtimeCompletion, NotCompleteBeforeEveryAgentReported) {
  RealtimeCompletion c(2);
  EXPECT_FALSE(c.complete());
  c.report(0, 5, true);
  EXPECT_FALSE(c.complete());
  c.report(1, 5, true);
  EXPECT_TRUE(c.complete());
}

TEST(RealtimeCompletion, AnUnfinishedAgentKeepsTheMissionGoing) {
  RealtimeCompletion c(2);
  c.report(0, 5, true);
  c.report(1, 5, false);
  EXPECT_FALSE(c.complete());
  c.report(1, 6, true);
  EXPECT_FALSE(c.complete());  // agent 0 has not reported step 6 yet
  c.report(0, 6, true);
  EXPECT_TRUE(c.complete());
}

// The race a latest-report rule gets wrong: the SN's last bundle was acked
// at step 100, the GN took it at step 99, and the GN's report of step 99 is
// still on its way while its (finished) report of step 98 is at hand.
TEST(RealtimeCompletion, AFinishedReportOfAnOlderStepDoesNotVouchForLaterSteps) {
  RealtimeCompletion c(2);
  const std::size_t sn = 0;
  const std::size_t gn = 1;
  c.report(gn, 98, true);
  c.report(sn, 99, false);
  c.report(sn, 100, true);
  EXPECT_FALSE(c.complete());
  c.report(gn, 99, false);
  c.report(gn, 100, false);
  EXPECT_FALSE(c.complete());
  c.report(gn, 103, true);     // skipped 101 and 102
  EXPECT_FALSE(c.complete());  // the SN reported only up to 100
  c.report(sn, 102, true);
  EXPECT_FALSE(c.complete());
  c.report(sn, 104, true);
  EXPECT_TRUE(c.complete());
}

TEST(RealtimeCompletion, AReReportOfAnOldStepAfterARestartChangesNothing) {
  RealtimeCompletion c(2);
  c.report(0, 10, true);
  c.report(1, 10, true);
  EXPECT_TRUE(c.complete());
  c.report(1, 9, false);
  EXPECT_TRUE(c.complete());
}

TEST(RealtimeCompletion, ALostAgentCountsAsFinished) {
  RealtimeCompletion c(3);
  c.report(0, 4, true);
  c.report(1, 4, true);
  EXPECT_FALSE(c.complete());
  c.lose(2);
  EXPECT_TRUE(c.complete());
  c.report(2, 5, false);  // too late: it is gone
  EXPECT_TRUE(c.complete());
}
