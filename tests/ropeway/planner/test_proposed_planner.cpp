// The proposed method: legal plans, its restart keeps the fewest ropes with
// ties to the lowest initial point, skipping and stopping restarts changes
// no plan, and threads change nothing.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "ropeway/planner/merge_phase.hpp"
#include "ropeway/planner/plan_checker.hpp"
#include "ropeway/planner/proposed_planner.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

RopeParameters with_q(double q) { return {10.0, 10.0, std::numbers::pi / 2, q}; }

bool same(const RopePlan& a, const RopePlan& b) {
  if (a.merged_points.size() != b.merged_points.size() || a.ropes.size() != b.ropes.size()) return false;
  for (std::size_t i = 0; i < a.merged_points.size(); ++i) {
    if (!(a.merged_points[i].position == b.merged_points[i].position) ||
        a.merged_points[i].members != b.merged_points[i].members)
      return false;
  }
  for (std::size_t e = 0; e < a.ropes.size(); ++e) {
    if (a.ropes[e].a != b.ropes[e].a || a.ropes[e].b != b.ropes[e].b) return false;
  }
  return true;
}

TEST(MergePhase, ConvergesToTheMeanOfItsMembers) {
  const std::vector<Vec3> points{{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {20, 0, 0}};
  const PointGrid grid(points, 5.0);
  const auto m = merge_around(points[0], grid, points, 3.0, std::nullopt);
  EXPECT_EQ(m.members, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(m.position, (Vec3{2, 0, 0}));
}

TEST(MergePhase, AnAnchorKeepsThePointWithinOneRope) {
  const std::vector<Vec3> points{{10, 0, 0}, {14, 0, 0}};
  const PointGrid grid(points, 5.0);
  const auto m = merge_around(points[0], grid, points, 5.0, MergeAnchor{{0, 0, 0}, 10.0});
  EXPECT_LE(norm(m.position), 10.0);
  for (std::size_t s : m.members) EXPECT_LE(distance(points[s], m.position), 5.0);
}

TEST(ProposedPlanner, TheChainGrowsWhenTheMergeRadiusReachesARope) {
  // q·r_d = l_max = 10 (the trap: docs/ropeway.md#the-trap-and-the-reading-chosen): a literal main phase
  // would stop after one merged point. Points every 4 m on a 60 m line need several.
  std::vector<Vec3> line;
  for (int i = 0; i <= 15; ++i) line.push_back({4.0 * i, 0, 0});
  const RopePlan plan = plan_proposed_from(line, with_q(1.0), 0);
  EXPECT_TRUE(check_plan(line, with_q(1.0), plan).empty());
  std::size_t non_empty = 0;
  for (const auto& m : plan.merged_points) non_empty += m.members.empty() ? 0 : 1;
  EXPECT_GE(non_empty, 3u);
  // Main-phase ropes join consecutive merged points 0-1, 1-2, ...
  EXPECT_EQ(plan.ropes[0].a, 0u);
  EXPECT_EQ(plan.ropes[0].b, 1u);
  EXPECT_EQ(plan.ropes[1].a, 1u);
}

TEST(ProposedPlanner, EveryPointIsMergedEvenWhenTheMeanDriftsAwayFromIt) {
  // Two far-apart clusters, so the second is left to the leftover phase. Its
  // merge starting at x = 100 drifts to the heavy end and drops x = 100
  // itself, which must still be merged later.
  std::vector<Vec3> points;
  for (double base : {0.0, 100.0}) {
    points.push_back({base, 0, 0});
    for (int i = 0; i < 6; ++i) points.push_back({base + 2, 0, 0});
    for (int i = 0; i < 10; ++i) points.push_back({base + 3.6, 0, 0});
  }
  const RopeParameters p{10.0, 10.0, std::numbers::pi / 2, 0.2};
  const auto plan = plan_proposed(points, p, 1);
  const auto problems = check_plan(points, p, plan.plan);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(ProposedPlanner, KeepsTheRestartWithFewestRopesLowestIndexOnTies) {
  const auto points = ropeway_trail_map();
  const auto p = with_q(0.75);
  const ProposedPlan best = plan_proposed(points, p, 1);
  std::size_t fewest = SIZE_MAX, first = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t ropes = plan_proposed_from(points, p, i).ropes.size();
    if (ropes < fewest) {
      fewest = ropes;
      first = i;
    }
  }
  EXPECT_EQ(best.plan.ropes.size(), fewest);
  EXPECT_EQ(best.initial_point, first);
  EXPECT_TRUE(same(best.plan, plan_proposed_from(points, p, first)));
}

TEST(ProposedPlanner, ThreadCountDoesNotChangeThePlan) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 30);
  std::vector<Vec3> points;
  for (int i = 0; i < 150; ++i) points.push_back({u(rng), u(rng), u(rng) / 3});
  for (double q : {1.0, 0.5}) {
    const auto one = plan_proposed(points, with_q(q), 1);
    for (unsigned t : {2u, 3u, 7u}) {
      const auto many = plan_proposed(points, with_q(q), t);
      EXPECT_EQ(many.initial_point, one.initial_point) << t;
      EXPECT_TRUE(same(many.plan, one.plan)) << t;
    }
  }
}

// Restarts skipped for a repeated first merged point, or stopped once they
// cannot win, must leave exactly the plan that growing every restart gives:
// on the paper's maps, and on random sets dense enough that many restarts
// share a first merged point.
TEST(ProposedPlanner, SkippingAndStoppingRestartsChangesNoPlan) {
  std::vector<std::vector<Vec3>> sets{ropeway_grid_map(), ropeway_trail_map()};
  std::mt19937_64 rng(5);
  for (const double side : {20.0, 60.0}) {
    std::uniform_real_distribution<double> u(0, side);
    std::vector<Vec3> points;
    for (int i = 0; i < 300; ++i) points.push_back({u(rng), u(rng), u(rng) / 4});
    sets.push_back(points);
  }
  for (const auto& points : sets) {
    for (const double q : {0.75, 0.25, 1.0}) {
      const auto reference = plan_proposed_exhaustive(points, with_q(q), 1);
      for (const unsigned threads : {1u, 2u}) {
        const auto fast = plan_proposed(points, with_q(q), threads);
        EXPECT_EQ(fast.initial_point, reference.initial_point) << points.size() << " q " << q;
        EXPECT_TRUE(same(fast.plan, reference.plan)) << points.size() << " q " << q;
      }
    }
  }
}

TEST(ProposedPlanner, EveryRestartUpTo2000PointsThenEightRootN) {
  EXPECT_EQ(proposed_restart_budget(98), 98u);
  EXPECT_EQ(proposed_restart_budget(2000), 2000u);
  EXPECT_EQ(proposed_restart_budget(2001), 358u);  // ceil(8 * 44.73)
  EXPECT_EQ(proposed_restart_budget(10000), 800u);
}

// Above 2,000 points the budgeted search: a legal plan, the one its winning
// restart grows, the same on one and two threads.
TEST(ProposedPlanner, BudgetedSearchOnALargeMapIsLegalAndThreadIndependent) {
  const auto points = ropeway_jittered_grid(2500);
  const auto p = with_q(0.75);
  const auto one = plan_proposed(points, p, 1);
  const auto two = plan_proposed(points, p, 2);
  EXPECT_EQ(one.initial_point, two.initial_point);
  EXPECT_TRUE(same(one.plan, two.plan));
  EXPECT_TRUE(same(one.plan, plan_proposed_from(points, p, one.initial_point)));
  const auto problems = check_plan(points, p, one.plan);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

}  // namespace
