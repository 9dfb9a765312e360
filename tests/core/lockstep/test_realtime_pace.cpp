// A real-time clock's view of its reports: completion, lag, and a warning
// when the run falls behind, not repeated on every step.
#include "core/lockstep/realtime_pace.hpp"

#include <gtest/gtest.h>

using namespace covernet::core;

TEST(RealtimePace, CompletesWhenEveryAgentIsFinishedPastACommonStep) {
  RealtimePace pace(2, 0.010);
  pace.report(0, 0, false, 0.001);
  pace.report(1, 0, true, 0.002);
  EXPECT_FALSE(pace.complete());
  pace.report(0, 1, true, 0.011);
  pace.report(1, 1, true, 0.012);
  EXPECT_TRUE(pace.complete());
  EXPECT_EQ(pace.lag_summary().steps, 2u);
}

TEST(RealtimePace, KeepingUpGivesNoWarning) {
  RealtimePace pace(1, 0.010);
  for (std::uint64_t k = 0; k < 100; ++k) {
    const double now = static_cast<double>(k) * 0.010 + 0.002;
    pace.report(0, k, false, now);
    EXPECT_FALSE(pace.falling_behind(now).has_value());
  }
  EXPECT_TRUE(pace.lag_summary().kept_up());
}

TEST(RealtimePace, FallingBehindWarnsOncePerInterval) {
  RealtimePace pace(1, 0.010);
  int warnings = 0;
  // Every step takes 20 ms: the lag grows by a step every other step. 12 s of wall time.
  for (std::uint64_t k = 0; k < 600; ++k) {
    const double now = static_cast<double>(k) * 0.020;
    pace.report(0, k, false, now);
    if (const auto w = pace.falling_behind(now)) {
      ++warnings;
      EXPECT_NE(w->find("behind their schedule"), std::string::npos) << *w;
    }
  }
  EXPECT_EQ(warnings, 3);  // at about 0.02 s, 5.02 s, 10.02 s
  EXPECT_FALSE(pace.lag_summary().kept_up());
}

TEST(RealtimePace, ALostAgentIsNeitherWaitedForNorUnfinished) {
  RealtimePace pace(2, 0.010);
  pace.report(0, 3, true, 0.031);
  pace.lose(1);
  EXPECT_TRUE(pace.complete());
}
