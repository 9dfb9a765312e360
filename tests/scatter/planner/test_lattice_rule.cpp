// The shifted Fibonacci lattice for N(0, I_2): equal weights summing to 1,
// low moments close to the normal's, shifts that differ, and sizes that are
// not Fibonacci numbers refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "scatter/planner/lattice_rule.hpp"

namespace {
using namespace covernet::core;

TEST(LatticeRule, MatchesTheNormalsLowMoments) {
  const auto rule = fibonacci_lattice_normal_2d(4181);
  ASSERT_EQ(rule.size(), 4181u);
  double w = 0.0, mx = 0.0, my = 0.0, xx = 0.0, yy = 0.0, xy = 0.0;
  for (const auto& node : rule) {
    w += node.weight;
    mx += node.weight * node.z.x();
    my += node.weight * node.z.y();
    xx += node.weight * node.z.x() * node.z.x();
    yy += node.weight * node.z.y() * node.z.y();
    xy += node.weight * node.z.x() * node.z.y();
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
  EXPECT_NEAR(mx, 0.0, 5e-3);
  EXPECT_NEAR(my, 0.0, 5e-3);
  EXPECT_NEAR(xx, 1.0, 1e-2);
  EXPECT_NEAR(yy, 1.0, 1e-2);
  EXPECT_NEAR(xy, 0.0, 1e-2);
}

TEST(LatticeRule, ShiftsDifferAndAreReproducible) {
  const auto a = fibonacci_lattice_normal_2d(987, 0);
  const auto b = fibonacci_lattice_normal_2d(987, 1);
  EXPECT_NE(a[0].z, b[0].z);
  EXPECT_EQ(fibonacci_lattice_normal_2d(987, 1)[5].z, b[5].z);
}

TEST(LatticeRule, RefusesSizesThatAreNotFibonacciNumbers) {
  EXPECT_TRUE(lattice_size_problem(4181) == std::nullopt);
  EXPECT_TRUE(lattice_size_problem(13) == std::nullopt);
  EXPECT_NE(lattice_size_problem(4000), std::nullopt);
  EXPECT_NE(lattice_size_problem(8), std::nullopt);
  EXPECT_THROW(fibonacci_lattice_normal_2d(100), std::invalid_argument);
}

}  // namespace
