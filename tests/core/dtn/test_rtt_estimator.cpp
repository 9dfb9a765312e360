// RFC 6298's round-trip estimate in steps: first sample, smoothing, the
// timeout it implies and its floors.
#include "core/dtn/rtt_estimator.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace covernet::core;

TEST(RttEstimator, BeforeAnySampleTheInitialTimeoutHolds) {
  const RttEstimator e(25.0);
  EXPECT_FALSE(e.measured());
  EXPECT_EQ(e.timeout_steps(2), 25u);
  EXPECT_EQ(e.timeout_steps(40), 40u);  // never below the floor
}

TEST(RttEstimator, FirstSampleSetsSmoothedAndHalfAsVariation) {
  RttEstimator e(25.0);
  e.sample(4.0);
  EXPECT_TRUE(e.measured());
  EXPECT_DOUBLE_EQ(e.smoothed(), 4.0);
  EXPECT_DOUBLE_EQ(e.variation(), 2.0);
  EXPECT_EQ(e.timeout_steps(2), 12u);  // 4 + 4 x 2
}

TEST(RttEstimator, LaterSamplesAreSmoothedWithRfcGains) {
  RttEstimator e(25.0);
  e.sample(4.0);
  e.sample(8.0);
  // RTTVAR = 3/4 x 2 + 1/4 x |4 - 8| = 2.5; SRTT = 7/8 x 4 + 1/8 x 8 = 4.5
  EXPECT_DOUBLE_EQ(e.variation(), 2.5);
  EXPECT_DOUBLE_EQ(e.smoothed(), 4.5);
  EXPECT_EQ(e.timeout_steps(2), 15u);  // 4.5 + 10 = 14.5, whole steps: 15
}

TEST(RttEstimator, SteadyRoundTripsConvergeToTheRoundTripPlusOneTick) {
  RttEstimator e(100.0);
  for (int i = 0; i < 200; ++i) e.sample(3.0);
  EXPECT_NEAR(e.smoothed(), 3.0, 1e-9);
  EXPECT_LT(e.variation(), 1e-9);
  EXPECT_EQ(e.timeout_steps(2), 4u);  // SRTT + G: an ack one step late still beats the timer
  EXPECT_EQ(e.timeout_steps(5), 5u);
}

TEST(RttEstimator, AJitteryLinkGetsATimeoutAboveMostOfItsRoundTrips) {
  RttEstimator e(100.0);
  const double trips[] = {3, 5, 2, 9, 4, 3, 6, 2, 8, 4};
  for (int round = 0; round < 20; ++round) {
    for (double t : trips) e.sample(t);
  }
  EXPECT_GE(e.timeout_steps(2), 9u);
}

TEST(RttEstimator, RestoreResumesTheEstimate) {
  RttEstimator e(25.0);
  e.restore(6.0, 1.0, 7);
  EXPECT_TRUE(e.measured());
  EXPECT_EQ(e.samples(), 7u);
  EXPECT_EQ(e.timeout_steps(2), 10u);
}

TEST(RttEstimator, RejectsNonsense) {
  EXPECT_THROW(RttEstimator(0.0), std::invalid_argument);
  EXPECT_THROW(RttEstimator(5.0, 0.0), std::invalid_argument);
  RttEstimator e(5.0);
  EXPECT_THROW(e.sample(-1.0), std::invalid_argument);
}
