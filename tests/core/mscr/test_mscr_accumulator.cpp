#include "core/mscr/mscr_accumulator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

using covernet::core::BlockGrid;
using covernet::core::BlockIndex;
using covernet::core::MscrAccumulator;
using covernet::core::naive_mscr;

TEST(MscrAccumulator, EmptyIsZero) {
  MscrAccumulator acc(5);
  EXPECT_EQ(acc.mscr(), 0.0);
  for (double r : acc.level_ratios()) EXPECT_EQ(r, 0.0);
}

// Paper worked example (N = 3): 7 sensed level-3 blocks spread so that 5
// level-2 blocks and 3 level-1 blocks are sensed; Q = (7/64 + 5/16 + 3/4)/3 = 0.39.
TEST(MscrAccumulator, PaperWorkedExample) {
  MscrAccumulator acc(3);
  const std::vector<BlockIndex> finest = {
      {3, 0, 0}, {3, 1, 0},  // level-2 (0,0), level-1 (0,0)
      {3, 2, 0},             // level-2 (1,0)
      {3, 4, 0}, {3, 5, 1},  // level-2 (2,0), level-1 (1,0)
      {3, 0, 4},             // level-2 (0,2), level-1 (0,1)
      {3, 2, 2},             // level-2 (1,1), level-1 (0,0)
  };
  for (auto b : finest) EXPECT_TRUE(acc.add(b));
  EXPECT_EQ(acc.sensed_at(3), 7u);
  EXPECT_EQ(acc.sensed_at(2), 5u);
  EXPECT_EQ(acc.sensed_at(1), 3u);
  EXPECT_NEAR(acc.mscr(), (7.0 / 64 + 5.0 / 16 + 3.0 / 4) / 3, 1e-12);
  EXPECT_NEAR(acc.mscr(), 0.39, 0.005);  // printed to two digits in the paper
  EXPECT_DOUBLE_EQ(acc.level_ratio(1), 0.75);
  EXPECT_DOUBLE_EQ(acc.level_ratio(2), 5.0 / 16);
}

TEST(MscrAccumulator, DuplicateChangesNothing) {
  MscrAccumulator acc(4);
  EXPECT_TRUE(acc.add({4, 3, 7}));
  const double q = acc.mscr();
  EXPECT_FALSE(acc.add({4, 3, 7}));
  EXPECT_EQ(acc.mscr(), q);
  EXPECT_EQ(acc.sensed_at(4), 1u);
}

TEST(MscrAccumulator, FullGridIsOne) {
  MscrAccumulator acc(3);
  for (std::uint32_t r = 0; r < 8; ++r)
    for (std::uint32_t c = 0; c < 8; ++c) acc.add({3, c, r});
  EXPECT_NEAR(acc.mscr(), 1.0, 1e-12);
  for (double ratio : acc.level_ratios()) EXPECT_DOUBLE_EQ(ratio, 1.0);
}

TEST(MscrAccumulator, WeightsSelectLevels) {
  MscrAccumulator only_coarse(3, {1.0, 0.0, 0.0});
  only_coarse.add({3, 0, 0});
  EXPECT_DOUBLE_EQ(only_coarse.mscr(), 0.25);
  MscrAccumulator only_fine(3, {0.0, 0.0, 1.0});
  only_fine.add({3, 0, 0});
  EXPECT_DOUBLE_EQ(only_fine.mscr(), 1.0 / 64);
}

TEST(MscrAccumulator, RejectsBadInput) {
  EXPECT_THROW(MscrAccumulator(0), std::invalid_argument);
  EXPECT_THROW(MscrAccumulator(3, {0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(MscrAccumulator(3, {0.5, 0.6, -0.1}), std::invalid_argument);
  EXPECT_THROW(MscrAccumulator(3, {0.5, 0.2, 0.2}), std::invalid_argument);
  MscrAccumulator acc(3);
  EXPECT_THROW(acc.add({2, 0, 0}), std::out_of_range);
  EXPECT_THROW(acc.add({3, 8, 0}), std::out_of_range);
}

// Property: on random sequences (with duplicates) the incremental value and the
// per-level counts equal a full recomputation after every single update.
class MscrProperty : public ::testing::TestWithParam<int> {};

TEST_P(MscrProperty, IncrementalEqualsNaive) {
  const int depth = GetParam();
  std::mt19937_64 rng(1234 + static_cast<unsigned>(depth));
  const std::uint32_t edge = BlockGrid::blocks_per_edge(depth);
  std::uniform_int_distribution<std::uint32_t> cell(0, edge - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> weights(static_cast<std::size_t>(depth));
  double total = 0.0;
  for (double& w : weights) total += (w = u(rng));
  for (double& w : weights) w /= total;

  for (int trial = 0; trial < 20; ++trial) {
    MscrAccumulator acc(depth, weights);
    std::vector<BlockIndex> seen;
    for (int k = 0; k < 200; ++k) {
      BlockIndex b{depth, cell(rng), cell(rng)};
      // a duplicate a third of the time
      if (!seen.empty() && u(rng) < 0.33) b = seen[rng() % seen.size()];
      const bool was_known = acc.is_sensed(b);
      EXPECT_EQ(acc.add(b), !was_known);
      seen.push_back(b);
      ASSERT_NEAR(acc.mscr(), naive_mscr(depth, seen, weights), 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Depths, MscrProperty, ::testing::Values(1, 2, 3, 5, 8));
