// Lag of a real-time run's steps behind their wall-clock schedule: a step is
// done once every agent reported it or a later one; percentiles by rank.
#include "core/lockstep/schedule_lag.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace covernet::core;

TEST(ScheduleLag, AStepIsDoneWhenTheLastAgentReportsIt) {
  ScheduleLag lag(2, 0.010);
  lag.report(0, 0, 0.001);
  EXPECT_FALSE(lag.latest_s().has_value());
  lag.report(1, 0, 0.004);
  ASSERT_TRUE(lag.latest_s().has_value());
  EXPECT_DOUBLE_EQ(*lag.latest_s(), 0.004);
  lag.report(1, 1, 0.012);
  lag.report(0, 1, 0.013);
  EXPECT_NEAR(*lag.latest_s(), 0.003, 1e-12);  // due at 0.010, done when agent 0 reported
  EXPECT_EQ(lag.summary().steps, 2u);
}

TEST(ScheduleLag, SkippedStepsCountAsDoneLate) {
  ScheduleLag lag(1, 0.010);
  lag.report(0, 0, 0.002);
  lag.report(0, 4, 0.045);  // steps 1..3 were skipped: done at 0.045 too
  const ScheduleLagSummary s = lag.summary();
  EXPECT_EQ(s.steps, 5u);
  EXPECT_NEAR(s.max_s, 0.035, 1e-12);  // step 1, due at 0.010
  EXPECT_NEAR(*lag.latest_s(), 0.005, 1e-12);
}

TEST(ScheduleLag, PercentilesByNearestRank) {
  ScheduleLag lag(1, 0.010);
  // 100 steps: 98 of them 1 ms late, one 5 ms, one 30 ms.
  for (std::uint64_t k = 0; k < 100; ++k) {
    double late = 0.001;
    if (k == 40) late = 0.005;
    if (k == 70) late = 0.030;
    lag.report(0, k, static_cast<double>(k) * 0.010 + late);
  }
  const ScheduleLagSummary s = lag.summary();
  EXPECT_EQ(s.steps, 100u);
  EXPECT_NEAR(s.p50_s, 0.001, 1e-9);
  EXPECT_NEAR(s.p99_s, 0.005, 1e-9);
  EXPECT_NEAR(s.max_s, 0.030, 1e-9);
  EXPECT_NEAR(s.p99_steps(), 0.5, 1e-6);
  EXPECT_TRUE(s.kept_up());
}

TEST(ScheduleLag, ARunThatFallsBehindDidNotKeepUp) {
  ScheduleLag lag(1, 0.010);
  for (std::uint64_t k = 0; k < 50; ++k) lag.report(0, k, static_cast<double>(k) * 0.012);
  EXPECT_FALSE(lag.summary().kept_up());
  EXPECT_GT(lag.summary().p99_steps(), 1.0);
}

TEST(ScheduleLag, EarlyIsNoLagAndOldReportsAreIgnored) {
  ScheduleLag lag(1, 0.010);
  lag.report(0, 3, 0.020);  // steps 0..3, step 3 due at 0.030: early
  EXPECT_DOUBLE_EQ(*lag.latest_s(), 0.0);
  lag.report(0, 2, 0.500);  // a restarted process re-reporting: nothing new
  EXPECT_EQ(lag.summary().steps, 4u);
  EXPECT_NEAR(lag.summary().max_s, 0.020, 1e-12);
}

TEST(ScheduleLag, ALostAgentNoLongerHoldsStepsBack) {
  ScheduleLag lag(2, 0.010);
  lag.report(0, 0, 0.001);
  lag.lose(1);
  lag.report(0, 1, 0.011);
  EXPECT_EQ(lag.summary().steps, 2u);
}

TEST(ScheduleLag, NoStepsNoLag) {
  const ScheduleLag lag(3, 0.010);
  EXPECT_EQ(lag.summary().steps, 0u);
  EXPECT_DOUBLE_EQ(lag.summary().p99_s, 0.0);
  EXPECT_THROW(ScheduleLag(1, 0.0), std::invalid_argument);
}
