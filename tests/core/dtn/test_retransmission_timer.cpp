// When a hop sends an unacknowledged bundle again: fixed timers as in sim and
// lockstep, measured ones from each link's round trips with Karn's rule,
// per-bundle back-off and one probe at a time to a silent link, and both
// saved forms.
#include "core/dtn/retransmission_timer.hpp"

#include <gtest/gtest.h>

#include "core/step/agent.hpp"

using namespace covernet::core;

namespace {
const BundleId a{"sn0", 1};
const BundleId b{"sn0", 2};
const BundleId c{"sn0", 3};

AckTimeout measured(double initial_steps) {
  AckTimeout t(2);
  t.measured = MeasuredAckTimeout{initial_steps, 3};
  return t;
}
}  // namespace

TEST(RetransmissionTimer, FixedTimeoutFallsDueAfterItsSteps) {
  RetransmissionTimer timer(AckTimeout(2));
  EXPECT_EQ(timer.next_due_step(), kNoEvent);
  EXPECT_FALSE(timer.transmit(a, "gn0", 10));
  EXPECT_TRUE(timer.in_flight(a));
  EXPECT_FALSE(timer.due(a, 11));
  EXPECT_TRUE(timer.due(a, 12));
  EXPECT_EQ(timer.next_due_step(), 12u);
  EXPECT_TRUE(timer.transmit(a, "gn0", 12));  // a retransmission
  EXPECT_EQ(timer.next_due_step(), 14u);      // no back-off for fixed timers
  timer.acknowledge(a, 13);
  EXPECT_FALSE(timer.in_flight(a));
  EXPECT_TRUE(timer.links().empty());  // nothing measured
}

TEST(RetransmissionTimer, ZeroFixedStepsMeansOne) {
  RetransmissionTimer timer(AckTimeout(0));
  timer.transmit(a, "gn0", 5);
  EXPECT_TRUE(timer.due(a, 6));
}

TEST(RetransmissionTimer, FixedSavedFormIsOriginSeqStep) {
  RetransmissionTimer timer(AckTimeout(2));
  timer.transmit(a, "gn0", 10);
  EXPECT_EQ(timer.save_flights().dump(), R"([["sn0",1,10]])");
  RetransmissionTimer restored(AckTimeout(2));
  restored.restore(timer.save_flights(), nullptr);
  EXPECT_TRUE(restored.due(a, 12));
  EXPECT_FALSE(restored.due(a, 11));
}

TEST(RetransmissionTimer, MeasuredWaitsTheInitialTimeoutUntilASample) {
  RetransmissionTimer timer(measured(30));
  timer.transmit(a, "gn0", 0);
  EXPECT_FALSE(timer.due(a, 29));
  EXPECT_TRUE(timer.due(a, 30));
}

TEST(RetransmissionTimer, AnAckOfABundleSentOnceIsARoundTripSample) {
  RetransmissionTimer timer(measured(30));
  timer.transmit(a, "gn0", 0);
  timer.transmit(b, "gn0", 0);
  timer.acknowledge(a, 5);
  ASSERT_EQ(timer.links().count("gn0"), 1u);
  EXPECT_DOUBLE_EQ(timer.links().at("gn0").smoothed(), 5.0);
  // b, still in flight, now waits what the measured link needs: 5 + 4 x 2.5 = 15.
  EXPECT_EQ(timer.timeout_steps("gn0"), 15u);
  EXPECT_FALSE(timer.due(b, 14));
  EXPECT_TRUE(timer.due(b, 15));
}

TEST(RetransmissionTimer, KarnsRuleTakesNoSampleFromARetransmittedBundle) {
  RetransmissionTimer timer(measured(4));
  timer.transmit(a, "gn0", 0);
  timer.transmit(a, "gn0", 4);
  timer.acknowledge(a, 5);
  EXPECT_TRUE(timer.links().empty() || !timer.links().at("gn0").measured());
}

TEST(RetransmissionTimer, EachUnackedRetransmissionDoublesTheBundlesTimeoutUpToTheCap) {
  RetransmissionTimer timer(measured(4));
  std::uint64_t step = 0;
  const std::uint64_t expected_waits[] = {4, 8, 16, 32, 32};  // cap: 3 doublings
  for (std::uint64_t wait : expected_waits) {
    timer.transmit(a, "gn0", step);
    EXPECT_EQ(timer.next_due_step(), step + wait);
    step += wait;
  }
}

TEST(RetransmissionTimer, MeasuredTimeoutNeverGoesBelowTheFixedFloor) {
  RetransmissionTimer timer(measured(30));
  for (std::uint64_t i = 0; i < 50; ++i) {
    const BundleId id{"sn1", i};
    timer.transmit(id, "gn0", i);
    timer.acknowledge(id, i);  // a zero-step round trip (acked in the same step)
  }
  EXPECT_EQ(timer.timeout_steps("gn0"), 2u);
}

TEST(RetransmissionTimer, MeasuredSavedFormKeepsAttemptsPeerAndEstimates) {
  RetransmissionTimer timer(measured(30));
  timer.transmit(a, "gn0", 0);
  timer.acknowledge(a, 6);
  timer.transmit(b, "gn0", 10);
  timer.transmit(b, "gn0", 40);
  RetransmissionTimer restored(measured(30));
  const nlohmann::json links = timer.save_links();
  restored.restore(timer.save_flights(), &links);
  EXPECT_EQ(restored.next_due_step(), timer.next_due_step());
  EXPECT_EQ(restored.timeout_steps("gn0"), timer.timeout_steps("gn0"));
  EXPECT_EQ(restored.links().at("gn0").samples(), 1u);
}

TEST(RetransmissionTimer, ForgetDropsWithoutASample) {
  RetransmissionTimer timer(measured(30));
  timer.transmit(a, "gn0", 0);
  timer.forget(a);
  EXPECT_FALSE(timer.in_flight(a));
  EXPECT_TRUE(timer.links().empty());
  EXPECT_FALSE(timer.any_due(1000));
}

TEST(RetransmissionTimer, FixedTimersResendEveryDueBundleInTheSameStep) {
  RetransmissionTimer timer(AckTimeout(2));
  timer.transmit(a, "gn0", 10);
  timer.transmit(b, "gn0", 10);
  timer.transmit(a, "gn0", 12);
  EXPECT_TRUE(timer.due(b, 12));  // no silence gate: sim and lockstep as always
}

// A peer that answers nothing (down, or restarting): one bundle goes per
// backed-off timeout, not every bundle in flight at each of its own timeouts.
TEST(RetransmissionTimer, ASilentLinkGetsOneProbePerBackedOffTimeout) {
  RetransmissionTimer timer(measured(4));
  for (const BundleId& id : {a, b, c}) timer.transmit(id, "gn0", 0);
  ASSERT_TRUE(timer.due(a, 4));
  EXPECT_TRUE(timer.transmit(a, "gn0", 4));  // the probe
  EXPECT_FALSE(timer.due(b, 4));
  EXPECT_FALSE(timer.due(c, 7));
  EXPECT_EQ(timer.next_due_step(), 8u);  // the gate: one timeout after the probe
  ASSERT_TRUE(timer.due(b, 8));
  timer.transmit(b, "gn0", 8);
  EXPECT_FALSE(timer.due(c, 15));
  EXPECT_TRUE(timer.due(c, 16));  // the second probe waited twice as long
}

TEST(RetransmissionTimer, AnAckFromTheSilentLinkReleasesItsWaitingBundles) {
  RetransmissionTimer timer(measured(4));
  for (const BundleId& id : {a, b, c}) timer.transmit(id, "gn0", 0);
  timer.transmit(a, "gn0", 4);
  EXPECT_FALSE(timer.due(b, 5));
  timer.acknowledge(a, 5);  // the peer answers
  EXPECT_TRUE(timer.due(b, 5));
  EXPECT_TRUE(timer.due(c, 5));
}

// Lost bundles on a link that answers: each goes again at its own timeout.
TEST(RetransmissionTimer, OnAnAnsweringLinkEveryLostBundleGoesAtItsTimeout) {
  RetransmissionTimer timer(measured(30));
  for (const BundleId& id : {a, b, c}) timer.transmit(id, "gn0", 0);
  timer.acknowledge(a, 2);  // srtt 2, rttvar 1: timeout 2 + 4 x 1 = 6
  ASSERT_EQ(timer.timeout_steps("gn0"), 6u);
  EXPECT_FALSE(timer.due(b, 5));
  timer.transmit(b, "gn0", 6);
  EXPECT_TRUE(timer.due(c, 6));
}

TEST(RetransmissionTimer, ASilentLinksProbeGateIsSavedAndRestored) {
  RetransmissionTimer timer(measured(4));
  for (const BundleId& id : {a, b}) timer.transmit(id, "gn0", 0);
  timer.transmit(a, "gn0", 4);
  ASSERT_TRUE(timer.any_silence());
  RetransmissionTimer restored(measured(4));
  const nlohmann::json links = timer.save_links();
  const nlohmann::json silence = timer.save_silence();
  restored.restore(timer.save_flights(), &links, &silence);
  EXPECT_EQ(restored.next_due_step(), 8u);
  EXPECT_FALSE(restored.due(b, 7));
  EXPECT_EQ(restored.save_silence(), silence);
}
