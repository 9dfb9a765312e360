#include "core/mscr/block_grid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using covernet::core::BlockGrid;
using covernet::core::BlockIndex;

TEST(BlockGrid, PaperScenarioFinestBlockIs32m) {
  BlockGrid grid(1024.0, 5);
  EXPECT_DOUBLE_EQ(grid.finest_block_size(), 32.0);
  EXPECT_EQ(BlockGrid::blocks_per_edge(5), 32u);
  EXPECT_EQ(BlockGrid::blocks_at(5), 1024u);
}

TEST(BlockGrid, LocatesInteriorPoints) {
  BlockGrid grid(1024.0, 5);
  EXPECT_EQ(grid.locate(16.0, 16.0), (BlockIndex{5, 0, 0}));
  EXPECT_EQ(grid.locate(100.0, 700.0), (BlockIndex{5, 3, 21}));
}

TEST(BlockGrid, InnerBoundaryGoesToHigherBlockFarEdgeIsClamped) {
  BlockGrid grid(1024.0, 5);
  EXPECT_EQ(grid.locate(32.0, 64.0), (BlockIndex{5, 1, 2}));
  EXPECT_EQ(grid.locate(1024.0, 1024.0), (BlockIndex{5, 31, 31}));
  EXPECT_EQ(grid.locate(-5.0, 2000.0), (BlockIndex{5, 0, 31}));
}

TEST(BlockGrid, ParentHalvesIndices) {
  EXPECT_EQ(BlockGrid::parent({5, 31, 6}), (BlockIndex{4, 15, 3}));
  EXPECT_EQ(BlockGrid::parent({1, 1, 0}), (BlockIndex{0, 0, 0}));
}

TEST(BlockGrid, RejectsBadParameters) {
  EXPECT_THROW(BlockGrid(0.0, 5), std::invalid_argument);
  EXPECT_THROW(BlockGrid(-1.0, 5), std::invalid_argument);
  EXPECT_THROW(BlockGrid(100.0, 0), std::invalid_argument);
  EXPECT_THROW(BlockGrid(100.0, BlockGrid::kMaxDepth + 1), std::invalid_argument);
}
