#pragma once
// The square sensing area split into 2^i x 2^i blocks at every level i = 1..N
// (docs/model.md#mscr). Maps field positions to finest-level blocks and blocks to parents.

#include <cstdint>

namespace covernet::core {

// A block at one level: column and row, 0-based from the area's origin corner.
struct BlockIndex {
  int level = 0;
  std::uint32_t col = 0;
  std::uint32_t row = 0;
  friend bool operator==(BlockIndex, BlockIndex) = default;
};

class BlockGrid {
 public:
  // Throws std::invalid_argument unless side > 0 and 1 <= depth <= kMaxDepth.
  BlockGrid(double side, int depth);

  static constexpr int kMaxDepth = 15;

  double side() const { return side_; }
  int depth() const { return depth_; }
  // Edge length of a finest-level block.
  double finest_block_size() const { return block_size_; }
  // Blocks along one edge at a level: 2^level.
  static std::uint32_t blocks_per_edge(int level) { return std::uint32_t{1} << level; }
  static std::uint64_t blocks_at(int level) { return std::uint64_t{1} << (2 * level); }

  // Finest-level block holding (x, y). Points on an inner boundary go to the
  // higher-index block; points outside the area are clamped to the grid.
  BlockIndex locate(double x, double y) const;

  static BlockIndex parent(BlockIndex b) { return {b.level - 1, b.col / 2, b.row / 2}; }
  // Row-major position of a block among the blocks of its level.
  static std::uint64_t linear(BlockIndex b) {
    return std::uint64_t{b.row} * blocks_per_edge(b.level) + b.col;
  }

 private:
  double side_;
  int depth_;
  double block_size_;
};

}  // namespace covernet::core
