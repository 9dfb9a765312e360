// The scatter drone: waits at home, flies a commanded target at its speed,
// drops with the landing draw of (seed, sensor), reports, flies home, waits;
// and its next event lets the clock skip the flights.
#include "scatter/scatter_drone_agent.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <variant>

#include "core/dtn/memory_bundle_store.hpp"
#include "scatter/planner/scatter_random.hpp"

using namespace covernet::core;

namespace {

ScatterDroneConfig config() {
  ScatterDroneConfig c;
  c.id = "uav0";
  c.landing = LandingModel{0.3, 0.2, 0.01, ScatterPoint{2.0, -2.0}};
  c.speed = 1.0;
  c.dt = 0.5;
  c.seed = 7;
  return c;
}

StepInput at(std::uint64_t step, std::vector<Envelope> inbox = {}) {
  return StepInput{step, static_cast<double>(step) * 0.5, std::move(inbox)};
}

Envelope command(std::uint64_t sensor, double x, double y, const std::string& from = "ground_station") {
  return Envelope{from, "uav0", 0, 0.0, ScatterCommand{sensor, 3, Vec3{x, y, 0.0}}};
}

template <class T>
std::optional<T> only(const std::vector<Envelope>& out) {
  std::optional<T> found;
  for (const Envelope& e : out) {
    if (const auto* p = std::get_if<T>(&e.payload)) {
      EXPECT_FALSE(found) << "more than one";
      found = *p;
    }
  }
  return found;
}

}  // namespace

TEST(ScatterDroneAgent, AnnouncesItWaitsAtHomeThenIdles) {
  MemoryBundleStore store;
  ScatterDroneAgent drone(config(), store);
  const StepOutput out = drone.step(at(0));
  const auto tel = only<Telemetry>(out.outbox);
  ASSERT_TRUE(tel);
  EXPECT_EQ(tel->activity, kScatterDroneWaiting);
  EXPECT_EQ(tel->motion.from, (Vec3{2.0, -2.0, 0.0}));
  EXPECT_EQ(out.outbox.front().to, "ground_station");
  EXPECT_EQ(out.next_event_step, kNoEvent);
  EXPECT_TRUE(out.finished);
  EXPECT_TRUE(drone.step(at(1)).outbox.empty());  // nothing changed: nothing sent
}

TEST(ScatterDroneAgent, FliesDropsReportsReturnsAndWaits) {
  MemoryBundleStore store;
  ScatterDroneAgent drone(config(), store);
  drone.step(at(0));
  // Target (2, 1) is 3 m from home: at 1 m/s the drone arrives at t = 1 + 3 = 4 s, step 8.
  StepOutput out = drone.step(at(2, {command(5, 2.0, 1.0)}));
  EXPECT_EQ(drone.phase(), ScatterDroneAgent::Phase::outbound);
  EXPECT_EQ(only<Telemetry>(out.outbox)->activity, kScatterDroneOutbound);
  EXPECT_EQ(out.next_event_step, 8u);
  EXPECT_FALSE(out.finished);

  out = drone.step(at(8));
  const auto drop = only<DropReport>(out.outbox);
  ASSERT_TRUE(drop);
  EXPECT_EQ(drop->sensor, 5u);
  EXPECT_EQ(drop->target_index, 3u);
  const ScatterPoint expected = config().landing.landing(ScatterPoint{2.0, 1.0}, scatter_landing_draw(7, 5));
  EXPECT_EQ(drop->landed, (Vec3{expected.x(), expected.y(), 0.0}));
  EXPECT_EQ(only<Telemetry>(out.outbox)->activity, kScatterDroneReturning);
  EXPECT_EQ(out.next_event_step, 14u);  // back home 3 s later
  EXPECT_EQ(out.counters.generated, 1u);

  out = drone.step(at(14));
  EXPECT_EQ(drone.phase(), ScatterDroneAgent::Phase::waiting);
  EXPECT_EQ(only<Telemetry>(out.outbox)->activity, kScatterDroneWaiting);
  EXPECT_EQ(out.next_event_step, kNoEvent);
  EXPECT_TRUE(out.finished);
}

TEST(ScatterDroneAgent, ArrivalBetweenStepsDropsAtTheNextStep) {
  MemoryBundleStore store;
  ScatterDroneConfig c = config();
  c.speed = 0.8;  // 3 m take 3.75 s: arrival at t = 4.75, dropped at step 10 (t = 5)
  ScatterDroneAgent drone(c, store);
  drone.step(at(0));
  EXPECT_EQ(drone.step(at(2, {command(0, 2.0, 1.0)})).next_event_step, 10u);
  EXPECT_FALSE(only<DropReport>(drone.step(at(9)).outbox));
  EXPECT_TRUE(only<DropReport>(drone.step(at(10)).outbox));
}

TEST(ScatterDroneAgent, RefusesCommandsWhileBusyAndFromOthers) {
  MemoryBundleStore store;
  ScatterDroneAgent drone(config(), store);
  drone.step(at(0));
  EXPECT_EQ(drone.step(at(1, {command(0, 2.0, 1.0, "uav1")})).counters.rejected, 1u);
  EXPECT_EQ(drone.phase(), ScatterDroneAgent::Phase::waiting);
  drone.step(at(2, {command(0, 2.0, 1.0)}));
  const StepOutput out = drone.step(at(3, {command(1, 0.0, 0.0)}));
  EXPECT_EQ(out.counters.rejected, 2u);
  EXPECT_EQ(drone.motion().to, (Vec3{2.0, 1.0, 0.0}));  // still on the first flight
}

TEST(ScatterDroneAgent, ResumesMidFlightFromItsSavedState) {
  MemoryBundleStore store;
  {
    ScatterDroneAgent drone(config(), store);
    drone.step(at(0));
    drone.step(at(2, {command(4, 2.0, 1.0)}));
  }
  ScatterDroneAgent resumed(config(), store);
  EXPECT_EQ(resumed.resumed_after(), 2u);
  EXPECT_EQ(resumed.phase(), ScatterDroneAgent::Phase::outbound);
  const StepOutput out = resumed.step(at(8));
  const auto drop = only<DropReport>(out.outbox);
  ASSERT_TRUE(drop);
  EXPECT_EQ(drop->sensor, 4u);
}

TEST(ScatterLandingDraw, IsTheExperimentsStreamAndDependsOnlyOnSeedAndSensor) {
  std::mt19937_64 rng(scatter_trial_seed(3, 0));
  for (std::size_t k = 0; k < 5; ++k) {
    const Eigen::Vector2d z = standard_normal_pair(rng);
    EXPECT_EQ(scatter_landing_draw(3, k), z) << k;
  }
  EXPECT_NE(scatter_landing_draw(3, 0), scatter_landing_draw(4, 0));
}
