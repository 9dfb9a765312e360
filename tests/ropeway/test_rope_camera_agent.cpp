// A rope camera agent alone: its observation bundles tile [0, T] exactly with
// its schedule's legs, go to the gateway under custody until acknowledged,
// and a neighbour's loss makes it dwell at the shared merged point.
#include "ropeway/rope_camera_agent.hpp"

#include <gtest/gtest.h>

#include "core/dtn/memory_bundle_store.hpp"

using namespace covernet::core;

namespace {
RopeCameraConfig config() {
  RopeCameraConfig c;
  c.id = "cam0";
  c.merged = {0, 1};
  c.ends = {Vec3{0, 0, 0}, Vec3{10, 0, 0}};
  c.speed = 1.0;
  c.range = 5.0;
  c.recovery_dwell = 7.0;
  c.ropes = {{"cam0", {0, 1}}, {"cam1", {1, 2}}, {"cam2", {2, 3}}};
  c.dt = 0.5;
  c.horizon = 45.0;
  return c;
}

struct Harness {
  explicit Harness(RopeCameraConfig c) : contacts(1), agent(std::move(c), store, contacts) {}
  // Steps at every step up to `last`, acknowledging every bundle at once;
  // returns the observations in the order they were sent.
  std::vector<CameraObservation> run_to(std::uint64_t last, std::uint64_t lose_cam1_at = kNoEvent) {
    std::vector<CameraObservation> seen;
    std::vector<Envelope> inbox;
    for (; step <= last; ++step) {
      StepInput in{step, 0.5 * static_cast<double>(step), inbox};
      if (step == lose_cam1_at)
        in.inbox.push_back(Envelope{kClockSender, "cam0", 0, in.time, AgentLost{"cam1"}});
      out = agent.step(in);
      inbox.clear();
      CustodyAck ack;
      for (const Envelope& e : out.outbox) {
        if (const auto* b = std::get_if<BundleTransfer>(&e.payload)) {
          EXPECT_EQ(e.to, "gateway");
          seen.push_back(*b->bundle.observation);
          ack.ids.push_back(b->bundle.id);
        }
      }
      if (!ack.ids.empty()) inbox.push_back(Envelope{"gateway", "cam0", step, in.time, ack});
    }
    return seen;
  }
  MemoryBundleStore store;
  ContactModel contacts;
  RopeCameraAgent agent;
  std::uint64_t step = 0;
  StepOutput out;
};
}  // namespace

TEST(RopeCameraAgent, ObservationsTileTheHorizonWithThePatrol) {
  Harness h(config());
  const std::vector<CameraObservation> seen = h.run_to(92);
  ASSERT_EQ(seen.size(), 5u);  // 10 s legs over 45 s: 4 whole, one cut at T
  double t = 0.0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].range, 5.0);
    EXPECT_EQ(seen[i].motion.t_begin, t);
    t = seen[i].motion.t_end;
  }
  EXPECT_EQ(t, 45.0);
  EXPECT_EQ(seen.back().motion.to, (Vec3{5, 0, 0}));
  EXPECT_TRUE(h.out.finished);
  EXPECT_EQ(h.out.counters.held, 0u);
  EXPECT_EQ(h.out.next_event_step, kNoEvent);
}

TEST(RopeCameraAgent, NextEventIsTheEndOfTheLeg) {
  Harness h(config());
  h.run_to(0);
  EXPECT_EQ(h.out.next_event_step, 20u);  // the first leg ends at 10 s
  EXPECT_FALSE(h.out.finished);
}

TEST(RopeCameraAgent, UnacknowledgedObservationsAreRetransmitted) {
  MemoryBundleStore store;
  ContactModel contacts(1);
  RopeCameraAgent agent(config(), store, contacts);
  std::uint64_t sends = 0;
  for (std::uint64_t k = 0; k <= 30; ++k) {
    const StepOutput out = agent.step(StepInput{k, 0.5 * static_cast<double>(k), {}});
    for (const Envelope& e : out.outbox) sends += std::holds_alternative<BundleTransfer>(e.payload);
  }
  EXPECT_GT(sends, 1u);  // the first leg's bundle, again and again
  EXPECT_EQ(store.held().size(), 1u);
}

TEST(RopeCameraAgent, ANeighboursLossMakesItGuardTheSharedPoint) {
  Harness h(config());
  // cam1 shares merged point 1 (end 1 of cam0's rope): lost at t = 5 s.
  const std::vector<CameraObservation> seen = h.run_to(92, 10);
  EXPECT_EQ(h.agent.guarding(), (std::set<std::size_t>{1}));
  EXPECT_EQ(h.agent.schedule().dwell(1), 7.0);
  EXPECT_EQ(h.agent.schedule().dwell(0), 0.0);
  // The leg under way was cut at 5 s, then it hovered 7 s at x = 10.
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[0].motion.t_end, 5.0);
  EXPECT_EQ(seen[1].motion, (MotionSegment{5.0, 10.0, {5, 0, 0}, {10, 0, 0}}));
  EXPECT_EQ(seen[2].motion, (MotionSegment{10.0, 17.0, {10, 0, 0}, {10, 0, 0}}));
  double t = 0.0;
  for (const CameraObservation& o : seen) {
    EXPECT_EQ(o.motion.t_begin, t);
    t = o.motion.t_end;
  }
  EXPECT_EQ(t, 45.0);
}

TEST(RopeCameraAgent, ALossElsewhereChangesNothing) {
  MemoryBundleStore store;
  ContactModel contacts(1);
  RopeCameraAgent agent(config(), store, contacts);
  const StepOutput out = agent.step(StepInput{0,
                                              0.0,
                                              {Envelope{kClockSender, "cam0", 0, 0.0, AgentLost{"cam2"}},
                                               Envelope{"gateway", "cam0", 0, 0.0, AgentLost{"cam1"}}}});
  EXPECT_TRUE(agent.guarding().empty());  // cam2's rope misses ours; only the clock declares losses
  EXPECT_EQ(out.counters.rejected, 1u);
}

TEST(RopeCameraAgent, ResumesFromItsStore) {
  MemoryBundleStore store;
  ContactModel contacts(1);
  {
    RopeCameraAgent agent(config(), store, contacts);
    for (std::uint64_t k = 0; k <= 30; ++k) agent.step(StepInput{k, 0.5 * static_cast<double>(k), {}});
  }
  RopeCameraAgent again(config(), store, contacts);
  EXPECT_EQ(again.resumed_after(), 30u);
  EXPECT_EQ(again.leg().motion, (MotionSegment{10.0, 20.0, {10, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(again.observations(), 1u);
}
