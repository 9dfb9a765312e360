// The ground station of a scatter mission: commands waiting drones in drone
// order without sending two to one target, records drops with their realised
// delta, and resumes from its saved state.
#include "scatter/scatter_planner_agent.hpp"

#include <gtest/gtest.h>

#include <variant>

#include "core/dtn/memory_bundle_store.hpp"
#include "scatter/planner/mi_greedy.hpp"
#include "scatter/scatter_drone_agent.hpp"

using namespace covernet::core;

namespace {

ScatterPlannerConfig config(int drones, ScatterMethod method = ScatterMethod::smi, int sensors = 4) {
  ScatterPlannerConfig c;
  for (int i = 0; i < drones; ++i) {
    c.drones.push_back("uav" + std::to_string(i));
    c.landing.push_back(LandingModel{0.3, 0.2, 0.01, ScatterPoint{2.0, -2.0}});
  }
  c.candidates = scatter_grid(5, 1.0);
  c.method = method;
  c.sensors = sensors;
  c.seed = 5;
  return c;
}

Envelope waiting(const std::string& drone, std::uint64_t seq = 0) {
  return Envelope{drone, "ground_station", seq, 0.0,
                  Telemetry{kScatterDroneRole, MotionSegment{}, kScatterDroneWaiting}};
}

Envelope drop(const std::string& drone, std::uint64_t sensor, Vec3 landed, std::uint64_t seq = 1) {
  return Envelope{drone, "ground_station", seq, 0.0, DropReport{sensor, 0, Vec3{}, landed}};
}

std::vector<ScatterCommand> commands(const StepOutput& out, std::vector<std::string>* to = nullptr) {
  std::vector<ScatterCommand> c;
  for (const Envelope& e : out.outbox) {
    if (const auto* p = std::get_if<ScatterCommand>(&e.payload)) {
      c.push_back(*p);
      if (to) to->push_back(e.to);
    }
  }
  return c;
}

StepInput at(std::uint64_t step, std::vector<Envelope> inbox) {
  return StepInput{step, static_cast<double>(step) * 0.5, std::move(inbox)};
}

}  // namespace

TEST(ScatterPlannerAgent, CommandsOnlyWaitingDronesFirstTheCentre) {
  MemoryBundleStore store;
  ScatterPlannerAgent planner(config(1), store);
  EXPECT_TRUE(commands(planner.step(at(0, {}))).empty());
  const StepOutput out = planner.step(at(1, {waiting("uav0")}));
  const auto c = commands(out);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].sensor, 0u);
  EXPECT_EQ(c[0].target_index, 12u);  // (2, 2), the grid centre
  EXPECT_EQ(c[0].target, (Vec3{2.0, 2.0, 0.0}));
  EXPECT_EQ(out.next_event_step, kNoEvent);
  EXPECT_FALSE(out.finished);
  // Busy until it says it waits again, even after its drop.
  EXPECT_TRUE(commands(planner.step(at(5, {drop("uav0", 0, Vec3{2.1, 1.9, 0.0})}))).empty());
  EXPECT_EQ(commands(planner.step(at(9, {waiting("uav0", 2)}))).size(), 1u);
}

TEST(ScatterPlannerAgent, RecordsDropsWithRealisedDeltaAndFinishes) {
  MemoryBundleStore store;
  ScatterPlannerAgent planner(config(1, ScatterMethod::mi, 2), store);
  planner.step(at(1, {waiting("uav0")}));
  ScatterGp reference(scatter_grid(5, 1.0), RbfKernel{});
  const ScatterPoint p{2.2, 1.7};
  const double delta = reference.realised_delta(p);
  StepOutput out = planner.step(at(5, {drop("uav0", 0, Vec3{2.2, 1.7, 0.0})}));
  ASSERT_EQ(planner.drops().size(), 1u);
  EXPECT_EQ(planner.drops()[0].delta, delta);
  EXPECT_EQ(planner.drops()[0].cumulative_delta, delta);
  EXPECT_EQ(planner.drops()[0].target_index, 12u);
  EXPECT_EQ(planner.drops()[0].t, 2.5);
  EXPECT_EQ(out.counters.delivered, 1u);
  EXPECT_EQ(planner.take_new_drops().size(), 1u);
  EXPECT_TRUE(planner.take_new_drops().empty());

  const auto second = commands(planner.step(at(9, {waiting("uav0", 2)})));
  ASSERT_EQ(second.size(), 1u);
  reference.place(p);
  EXPECT_EQ(second[0].target_index, greedy_mi_target(reference));
  out = planner.step(at(15, {drop("uav0", 1, Vec3{0.0, 0.0, 0.0}, 3)}));
  EXPECT_TRUE(out.finished);
  EXPECT_TRUE(commands(planner.step(at(19, {waiting("uav0", 4)}))).empty());  // all sensors dropped
}

TEST(ScatterPlannerAgent, RejectsDropsItDidNotCommandAndStrangers) {
  MemoryBundleStore store;
  ScatterPlannerAgent planner(config(2), store);
  planner.step(at(1, {waiting("uav0")}));
  const StepOutput out =
      planner.step(at(3, {drop("uav0", 7, Vec3{}), drop("uav1", 0, Vec3{}, 1), waiting("intruder")}));
  EXPECT_EQ(out.counters.rejected, 3u);
  EXPECT_TRUE(planner.drops().empty());
}

TEST(ScatterPlannerAgent, AssignsIdleDronesInOrderToDistinctTargets) {
  for (ScatterMethod method : kScatterMethods) {
    MemoryBundleStore store;
    ScatterPlannerAgent planner(config(3, method, 6), store);
    std::vector<std::string> to;
    // Inbox order is by sender: the planner must not depend on arrival order.
    const auto c = commands(planner.step(at(1, {waiting("uav0"), waiting("uav1"), waiting("uav2")})), &to);
    ASSERT_EQ(c.size(), 3u) << to_string(method);
    EXPECT_EQ(to, (std::vector<std::string>{"uav0", "uav1", "uav2"}));
    EXPECT_EQ(c[0].sensor, 0u);
    EXPECT_EQ(c[1].sensor, 1u);
    EXPECT_EQ(c[2].sensor, 2u);
    EXPECT_NE(c[0].target_index, c[1].target_index);
    EXPECT_NE(c[0].target_index, c[2].target_index);
    EXPECT_NE(c[1].target_index, c[2].target_index);

    // The same inputs give the same plan.
    MemoryBundleStore store2;
    ScatterPlannerAgent again(config(3, method, 6), store2);
    const auto c2 = commands(again.step(at(1, {waiting("uav0"), waiting("uav1"), waiting("uav2")})));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(c[i], c2[i]);
  }
}

TEST(ScatterPlannerAgent, ResumesWithTheSameGpAndAssignments) {
  const auto run = [](ScatterPlannerAgent& p, std::uint64_t from) {
    std::vector<ScatterCommand> out;
    if (from <= 1)
      for (auto& c : commands(p.step(at(1, {waiting("uav0"), waiting("uav1")})))) out.push_back(c);
    if (from <= 5)
      for (auto& c : commands(p.step(at(5, {drop("uav0", 0, Vec3{1.8, 2.3, 0.0})})))) out.push_back(c);
    if (from <= 9)
      for (auto& c : commands(p.step(at(9, {waiting("uav0", 2)})))) out.push_back(c);
    return out;
  };
  for (ScatterMethod method : kScatterMethods) {
    MemoryBundleStore whole_store;
    ScatterPlannerAgent whole(config(2, method, 5), whole_store);
    const auto expected = run(whole, 0);

    MemoryBundleStore store;
    std::vector<ScatterCommand> got;
    {
      ScatterPlannerAgent first(config(2, method, 5), store);
      got = commands(first.step(at(1, {waiting("uav0"), waiting("uav1")})));
      for (auto& c : commands(first.step(at(5, {drop("uav0", 0, Vec3{1.8, 2.3, 0.0})})))) got.push_back(c);
    }
    ScatterPlannerAgent resumed(config(2, method, 5), store);
    EXPECT_EQ(resumed.resumed_after(), 5u);
    ASSERT_EQ(resumed.drops().size(), 1u);
    EXPECT_EQ(resumed.drops()[0], whole.drops()[0]);
    for (auto& c : run(resumed, 9)) got.push_back(c);
    EXPECT_EQ(got, expected) << to_string(method);
  }
}
