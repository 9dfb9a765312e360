// The k-means baseline's nearest-centre grid answers what a linear scan in
// index order does, ties (duplicate centres) to the lowest index included.
#include <gtest/gtest.h>

#include <random>

#include "ropeway/planner/centre_index.hpp"

using namespace covernet::core;

namespace {

std::size_t scan(const std::vector<Vec3>& centres, Vec3 p) {
  std::size_t best = 0;
  for (std::size_t c = 1; c < centres.size(); ++c) {
    if (dot(p - centres[c], p - centres[c]) < dot(p - centres[best], p - centres[best])) best = c;
  }
  return best;
}

TEST(CentreIndex, NearestIsTheLinearScansLowestIndexOnTies) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 80);
  for (const double cell : {0.5, 4.0, 30.0}) {
    std::vector<Vec3> centres;
    for (int i = 0; i < 120; ++i) centres.push_back({u(rng), u(rng), u(rng) / 5});
    centres.push_back(centres[7]);   // a duplicate: index 7 must win
    centres.push_back({200, 0, 0});  // far outside the rest
    const CentreIndex index(centres, cell);
    for (int q = 0; q < 500; ++q) {
      // Queries also off the centres' box, and exactly on centres.
      const Vec3 p =
          q % 10 == 0 ? centres[q % centres.size()] : Vec3{u(rng) * 1.5 - 20, u(rng) * 1.5 - 20, u(rng) / 5};
      ASSERT_EQ(index.nearest(p), scan(centres, p)) << "cell " << cell << " query " << q;
    }
  }
}

TEST(CentreIndex, OneCentreIsEveryonesNearest) {
  const std::vector<Vec3> centres{{5, 5, 1}};
  const CentreIndex index(centres, 1.0);
  EXPECT_EQ(index.nearest({-100, 40, 0}), 0u);
  EXPECT_EQ(index.nearest({5, 5, 1}), 0u);
}

}  // namespace
