// The k-means baseline: deterministic, smallest feasible k, legal plans.
#include <gtest/gtest.h>

#include <numbers>

#include "ropeway/planner/kmeans_cluster_bound.hpp"
#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/plan_checker.hpp"
#include "ropeway/planner/plan_json.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

RopeParameters with_q(double q) { return {10.0, 10.0, std::numbers::pi / 2, q}; }

TEST(KmeansPlanner, FindsTwoObviousClusters) {
  const std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {30, 0, 0}, {31, 0, 0}, {30, 1, 0}};
  const auto plan = plan_kmeans(points, with_q(0.2));
  EXPECT_EQ(plan.k, 2u);
  EXPECT_TRUE(check_plan(points, with_q(0.2), plan.plan).empty());
  // 30 m between the clusters: the spanning-tree rope is cut into 3 ropes of 10 m or less.
  std::size_t empty = 0;
  for (const auto& m : plan.plan.merged_points) empty += m.members.empty() ? 1 : 0;
  EXPECT_GE(empty, 2u);
}

TEST(KmeansPlanner, SameSeedSameClusters) {
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i) points.push_back({(i * 37 % 23) * 1.0, (i * 11 % 17) * 1.0, 0});
  EXPECT_EQ(kmeans_clusters(points, 5, 42, 100), kmeans_clusters(points, 5, 42, 100));
  const auto a = plan_kmeans(points, with_q(0.5));
  const auto b = plan_kmeans(points, with_q(0.5));
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.plan.ropes.size(), b.plan.ropes.size());
}

TEST(KmeansPlanner, OnePointGetsTwoPendantRopes) {
  const std::vector<Vec3> points{{3, 4, 0}};
  const auto plan = plan_kmeans(points, with_q(0.5));
  EXPECT_EQ(plan.plan.ropes.size(), 2u);
  EXPECT_TRUE(check_plan(points, with_q(0.5), plan.plan).empty());
}

TEST(RopeParameters, OutOfRangeValuesAreRejectedByName) {
  const std::vector<Vec3> points{{0, 0, 0}};
  RopeParameters p = with_q(1.5);
  EXPECT_THROW(make_plan_report("kmeans", points, p), std::invalid_argument);
  EXPECT_EQ(validate(p).value_or(""), "q (merging coefficient) must be in [0, 1], got 1.5");
  p = with_q(0.5);
  p.theta = 0.0;
  EXPECT_NE(validate(p).value_or("").find("theta must be in (0, 180]"), std::string::npos);
  p.theta = 1.0;
  p.lmax = -2;
  EXPECT_NE(validate(p).value_or("").find("lmax"), std::string::npos);
  EXPECT_THROW(make_plan_report("greedy", points, with_q(0.5)), std::invalid_argument);
}

// Above 1,000 points k is bracketed: still a legal plan, the same on one
// and two worker threads, k at least the lower bound.
TEST(KmeansPlanner, BracketedSearchOnALargeMapIsLegalAndThreadIndependent) {
  const auto points = ropeway_jittered_grid(1500);
  KmeansOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = plan_kmeans(points, with_q(0.75), one);
  const auto b = plan_kmeans(points, with_q(0.75), two);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.plan.ropes.size(), b.plan.ropes.size());
  for (std::size_t v = 0; v < a.plan.merged_points.size(); ++v)
    EXPECT_EQ(a.plan.merged_points[v].members, b.plan.merged_points[v].members);
  EXPECT_GE(a.k, separated_points_count(points, 7.5));
  const auto problems = check_plan(points, with_q(0.75), a.plan);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

}  // namespace
