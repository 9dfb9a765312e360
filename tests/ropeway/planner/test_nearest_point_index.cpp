// The ring search gives exactly the linear scan's answer (lowest id on ties).
#include <gtest/gtest.h>

#include <random>

#include "ropeway/planner/nearest_point_index.hpp"

using namespace covernet::core;

namespace {

std::size_t linear(const std::vector<Vec3>& p, Vec3 at, std::size_t except) {
  std::size_t best = SIZE_MAX;
  double best_d = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == except) continue;
    const double d = distance(at, p[i]);
    if (best == SIZE_MAX || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

TEST(NearestPointIndex, MatchesALinearScanWhileGrowing) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  std::uniform_int_distribution<int> lattice(-5, 5);
  NearestPointIndex index(4.0);
  std::vector<Vec3> p;
  EXPECT_EQ(index.nearest({0, 0, 0}, SIZE_MAX), SIZE_MAX);
  for (int i = 0; i < 300; ++i) {
    // Half on a 4 m lattice, so exact ties and cell-boundary points occur.
    const Vec3 v = i % 2 ? Vec3{u(rng), u(rng), u(rng) / 5} : Vec3{4.0 * lattice(rng), 4.0 * lattice(rng), 0};
    index.add(v);
    p.push_back(v);
    const Vec3 q = i % 3 ? Vec3{u(rng), u(rng), 0} : Vec3{4.0 * lattice(rng) + 2, 4.0 * lattice(rng), 0};
    ASSERT_EQ(index.nearest(q, SIZE_MAX), linear(p, q, SIZE_MAX)) << i;
    ASSERT_EQ(index.nearest(v, p.size() - 1), linear(p, v, p.size() - 1)) << i;
  }
}

}  // namespace
