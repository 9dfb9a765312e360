#include "core/mscr/block_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace covernet::core {

BlockGrid::BlockGrid(double side, int depth) : side_(side), depth_(depth) {
  if (!(side > 0.0) || !std::isfinite(side)) {
    throw std::invalid_argument("block grid: area side must be a positive finite number, got " +
                                std::to_string(side));
  }
  if (depth < 1 || depth > kMaxDepth) {
    throw std::invalid_argument("block grid: depth must be in [1, " + std::to_string(kMaxDepth) + "], got " +
                                std::to_string(depth));
  }
  block_size_ = side / static_cast<double>(blocks_per_edge(depth));
}

namespace {
std::uint32_t clamp_cell(double coordinate, double block_size, std::uint32_t cells) {
  if (!(coordinate > 0.0)) return 0;  // also maps NaN to the origin block
  const double cell = std::floor(coordinate / block_size);
  if (cell >= static_cast<double>(cells)) return cells - 1;
  return static_cast<std::uint32_t>(cell);
}
}  // namespace

BlockIndex BlockGrid::locate(double x, double y) const {
  const std::uint32_t cells = blocks_per_edge(depth_);
  return {depth_, clamp_cell(x, block_size_, cells), clamp_cell(y, block_size_, cells)};
}

}  // namespace covernet::core
