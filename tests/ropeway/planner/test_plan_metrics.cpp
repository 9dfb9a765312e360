// Angle achievement rate and movable distance on hand-made plans.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ropeway/planner/plan_metrics.hpp"

using namespace covernet::core;

namespace {

RopeParameters params() { return {10.0, 10.0, std::numbers::pi / 2, 0.5}; }

TEST(PlanMetrics, MovableDistanceSolvesTheBallCondition) {
  const std::vector<Vec3> points{{0, 5, 0}};
  const MergedPoint v{{0, 0, 0}, {0}};
  EXPECT_NEAR(movable_distance(points, v, {1, 0, 0}, 10.0), std::sqrt(75.0), 1e-12);
  EXPECT_NEAR(movable_distance(points, v, {0, 1, 0}, 10.0), 15.0, 1e-12);
  EXPECT_NEAR(movable_distance(points, v, {0, -1, 0}, 10.0), 5.0, 1e-12);
}

TEST(PlanMetrics, RightAngleCountsAndSharpAngleDoesNot) {
  const std::vector<Vec3> points{{0, 0, 0}, {10, 0, 0}};
  // Point 0 sees its ropes at 90 degrees, point 1 at 45 degrees.
  RopePlan plan{{{{0, 0, 0}, {0}}, {{5, 0, 0}, {1}}, {{0, 5, 0}, {}}, {{10, 5, 0}, {}}},
                {{0, 1}, {0, 2}, {1, 3}}};
  plan.merged_points[1].position = {5, 0, 0};
  plan.merged_points[3].position = {0, 5, 0};
  const auto m = plan_metrics(points, params(), plan);
  EXPECT_EQ(m.n_merged, 4u);
  EXPECT_EQ(m.n_ropes, 3u);
  EXPECT_EQ(m.n_cameras, 3u);
  EXPECT_DOUBLE_EQ(m.angle_rate, 0.5);
  // c_v is the minimum over a merged point's ropes: point 1 (member 5 m away,
  // along -x and towards (-1, 1)): min(5, ...) = 5.
  EXPECT_NEAR(m.movable_min, 5.0, 1e-12);
  EXPECT_NEAR(m.movable_mean, (10.0 + 5.0) / 2.0, 1e-12);
}

}  // namespace
