// The lower bound on k: a set of points pairwise more than 2 r apart, so no
// clustering with every member within r of its centre has fewer clusters.
#include <gtest/gtest.h>

#include <random>

#include "ropeway/planner/kmeans_cluster_bound.hpp"
#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

TEST(KmeansClusterBound, CountsPointsPairwiseFartherThanTwoRadii) {
  EXPECT_EQ(separated_points_count({}, 1.0), 0u);
  EXPECT_EQ(separated_points_count({{1, 2, 3}}, 1.0), 1u);
  // Four points 10 m apart on a line: radius 4.9 separates all, 5 (2 r = 10) none of the neighbours.
  const std::vector<Vec3> line{{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}};
  EXPECT_EQ(separated_points_count(line, 4.9), 4u);
  EXPECT_EQ(separated_points_count(line, 5.0), 2u);  // 0 and 20 (greedy, lowest index first)
  EXPECT_EQ(separated_points_count(line, 15.0), 1u);
  // Duplicates are one point, even at radius 0.
  EXPECT_EQ(separated_points_count({{1, 1, 0}, {1, 1, 0}, {4, 1, 0}}, 0.0), 2u);
}

// The greedy set a quadratic scan picks (lowest index first, every point
// farther than 2 r from those taken before it).
std::size_t brute_force_count(const std::vector<Vec3>& points, double radius) {
  std::vector<Vec3> taken;
  for (const Vec3& p : points) {
    bool near = false;
    for (const Vec3& t : taken) near = near || distance(p, t) <= 2.0 * radius;
    if (!near) taken.push_back(p);
  }
  return taken.size();
}

TEST(KmeansClusterBound, IsTheGreedySetOfAQuadraticScan) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-30, 70);
  std::vector<Vec3> points;
  for (int i = 0; i < 400; ++i) points.push_back({u(rng), u(rng), u(rng) / 6});
  for (const double radius : {0.3, 2.5, 7.5, 40.0}) {
    EXPECT_EQ(separated_points_count(points, radius), brute_force_count(points, radius)) << radius;
  }
}

// The bound is a lower bound: the baseline's k is never below it, on the
// paper's maps at every q of the tables and on a random set.
TEST(KmeansClusterBound, TheBaselinesKIsNeverBelowIt) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 50);
  std::vector<std::vector<Vec3>> sets{ropeway_grid_map(), ropeway_trail_map()};
  std::vector<Vec3> random;
  for (int i = 0; i < 150; ++i) random.push_back({u(rng), u(rng), u(rng) / 5});
  sets.push_back(random);
  for (const auto& points : sets) {
    for (const double q : {1.0, 0.75, 0.5, 0.25}) {
      RopeParameters p;
      p.q = q;
      const std::size_t bound = separated_points_count(points, p.merge_radius());
      EXPECT_GE(bound, 1u);
      EXPECT_GE(plan_kmeans(points, p).k, bound) << points.size() << " q " << q;
    }
  }
}

}  // namespace
