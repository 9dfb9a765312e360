// The k-means++ seeding's distance table: the grid-limited update keeps the
// values a scan of every point gives, the in-order draw is the plain
// sequential one, and the block draw picks the same points.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ropeway/planner/seed_distances.hpp"

using namespace covernet::core;

namespace {

TEST(SeedDistances, UpdatesMatchAScanAndDrawsMatchTheSequentialOne) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 100);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3> points;
  for (int i = 0; i < 700; ++i) points.push_back({u(rng), u(rng) * 0.6, u(rng) / 8});
  points.push_back(points[3]);  // a duplicate of a point
  for (const double cell : {1.0, 7.0, 60.0}) {
    const PointGrid grid(points, cell);
    SeedDistances table(points, grid, 3);
    std::vector<double> plain(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      plain[i] = dot(points[i] - points[3], points[i] - points[3]);
    for (int s = 0; s < 60; ++s) {
      double total = 0.0;
      for (double d : plain) total += d;
      ASSERT_EQ(table.total_in_order(), total);
      EXPECT_NEAR(table.total_by_blocks(), total, 1e-9 * total);
      for (int d = 0; d < 20; ++d) {
        const double draw = unit(rng) * total;
        double left = draw;
        std::size_t expected = points.size() - 1;
        for (std::size_t i = 0; i < plain.size(); ++i) {
          if (left < plain[i]) {
            expected = i;
            break;
          }
          left -= plain[i];
        }
        ASSERT_EQ(table.draw_in_order(draw), expected);
        EXPECT_EQ(table.draw_by_blocks(draw), expected);
      }
      const std::size_t seed = rng() % points.size();
      table.add_seed(seed);
      for (std::size_t i = 0; i < points.size(); ++i)
        plain[i] = std::min(plain[i], dot(points[i] - points[seed], points[i] - points[seed]));
      for (std::size_t i = 0; i < points.size(); ++i)
        ASSERT_EQ(table.at(i), plain[i]) << "cell " << cell << " i " << i;
    }
  }
}

}  // namespace
