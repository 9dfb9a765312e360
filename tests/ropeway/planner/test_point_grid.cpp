// The grid's range query equals brute force, before and after points leave
// play and come back.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ropeway/planner/point_grid.hpp"

using namespace covernet::core;

namespace {

std::vector<std::size_t> brute(const std::vector<Vec3>& p, const std::vector<bool>& gone, Vec3 c, double r) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!gone[i] && dot(p[i] - c, p[i] - c) <= r * r) out.push_back(i);
  }
  return out;
}

TEST(PointGrid, RangeQueryMatchesBruteForceAsPointsLeave) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-20, 60);
  std::vector<Vec3> p;
  for (int i = 0; i < 400; ++i) p.push_back({u(rng), u(rng), i % 3 == 0 ? 0.0 : u(rng) / 4});
  p.push_back({1e5, 0, 0});  // one far outlier: the grid must coarsen, not explode
  PointGrid grid(p, 3.0);
  std::vector<bool> gone(p.size(), false);
  for (int round = 0; round < 60; ++round) {
    const Vec3 c{u(rng), u(rng), u(rng) / 4};
    const double r = 2.0 + round % 13;
    std::vector<std::size_t> got;
    grid.for_each_within(c, r, [&](std::size_t i, double) { got.push_back(i); });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, brute(p, gone, c, r)) << "round " << round;
    for (int k = 0; k < 5; ++k) {
      const std::size_t i = rng() % p.size();
      grid.remove(i);
      gone[i] = true;
      EXPECT_FALSE(grid.in_play(i));
    }
  }
  EXPECT_EQ(grid.in_play_count(), static_cast<std::size_t>(std::count(gone.begin(), gone.end(), false)));
}

// The nearest-first search the planner's next target uses: rings 0..last
// visit every point in play once, and a point outside rings 0..r is farther
// than ring_clearance(c, r), also for queries off the grid.
TEST(PointGrid, RingsVisitEveryPointOnceAndTheClearanceIsALowerBound) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-10, 50);
  std::vector<Vec3> p;
  for (int i = 0; i < 300; ++i) p.push_back({u(rng) * 0.8, u(rng) * 0.8, u(rng)});
  PointGrid grid(p, 2.5);
  for (int i = 0; i < 300; i += 3) grid.remove(static_cast<std::size_t>(i));
  for (int round = 0; round < 40; ++round) {
    const Vec3 c{u(rng), u(rng), u(rng)};
    std::vector<int> seen(p.size(), 0);
    const std::int64_t last = grid.last_ring(c);
    for (std::int64_t ring = 0; ring <= last + 2; ++ring) {
      grid.for_each_in_ring(c, ring, [&](std::size_t i, double d2) {
        ++seen[i];
        EXPECT_DOUBLE_EQ(d2, dot(p[i] - c, p[i] - c));
      });
      const double clear = grid.ring_clearance(c, ring);
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (grid.in_play(i) && seen[i] == 0) {
          EXPECT_GT(distance(p[i], c), clear) << "round " << round;
        }
      }
    }
    for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(seen[i], grid.in_play(i) ? 1 : 0) << i;
  }
}

// The planner's main-phase ranking grows a restart on a scratch grid and
// puts its points back: afterwards every query answers as on a fresh grid.
TEST(PointGrid, PutBackUndoesRemoveInAnyOrder) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0, 40);
  std::vector<Vec3> p;
  for (int i = 0; i < 250; ++i) p.push_back({u(rng), u(rng), u(rng) / 4});
  PointGrid grid(p, 2.0);
  std::vector<bool> gone(p.size(), false);
  for (int round = 0; round < 50; ++round) {
    for (int k = 0; k < 8; ++k) {
      const std::size_t i = rng() % p.size();
      if (round % 3 == 2) {
        grid.put_back(i);
        gone[i] = false;
      } else {
        grid.remove(i);
        gone[i] = true;
      }
      ASSERT_EQ(grid.in_play(i), !gone[i]);
    }
    const Vec3 c{u(rng), u(rng), u(rng) / 4};
    std::vector<std::size_t> got;
    grid.for_each_within(c, 6.0, [&](std::size_t i, double) { got.push_back(i); });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, brute(p, gone, c, 6.0)) << "round " << round;
  }
  for (std::size_t i = 0; i < p.size(); ++i) grid.put_back(i);
  EXPECT_EQ(grid.in_play_count(), p.size());
  std::size_t seen = 0;
  for (std::int64_t ring = 0; ring <= grid.last_ring({0, 0, 0}); ++ring)
    grid.for_each_in_ring({0, 0, 0}, ring, [&](std::size_t, double) { ++seen; });
  EXPECT_EQ(seen, p.size());
}

}  // namespace
