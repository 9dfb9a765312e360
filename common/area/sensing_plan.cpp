#include "area/sensing_plan.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace covernet::core {

namespace {

void check_sub_area(Vec3 origin, double side, int blocks_per_edge) {
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) {
    throw std::invalid_argument("sensing plan: origin must be finite");
  }
  if (!std::isfinite(side) || !(side > 0.0)) {
    throw std::invalid_argument("sensing plan: side must be finite and > 0, got " + std::to_string(side));
  }
  if (blocks_per_edge < 1 || blocks_per_edge > kMaxPlanBlocksPerEdge) {
    throw std::invalid_argument("sensing plan: blocks per edge must be in [1, " +
                                std::to_string(kMaxPlanBlocksPerEdge) + "], got " +
                                std::to_string(blocks_per_edge));
  }
}

// Positions are built from half-block counts so that every policy yields
// bit-identical coordinates for the same block centre: (2i+1)/2 is exact, and
// so is every bfs centre, which is a whole number of half blocks.
class HalfBlockFrame {
 public:
  HalfBlockFrame(Vec3 origin, double side, int blocks_per_edge)
      : origin_(origin), block_(side / blocks_per_edge) {}
  Vec3 at(long long hx, long long hy) const {
    return {origin_.x + 0.5 * static_cast<double>(hx) * block_,
            origin_.y + 0.5 * static_cast<double>(hy) * block_, origin_.z};
  }
  Vec3 block_centre(long long col, long long row) const { return at(2 * col + 1, 2 * row + 1); }

 private:
  Vec3 origin_;
  double block_;
};

std::size_t block_count(int m) { return static_cast<std::size_t>(m) * static_cast<std::size_t>(m); }

}  // namespace

std::string_view to_string(SensingPolicy policy) {
  switch (policy) {
    case SensingPolicy::xy_sweep:
      return "xy_sweep";
    case SensingPolicy::eddy_sweep:
      return "eddy_sweep";
    case SensingPolicy::bfs:
      return "bfs";
  }
  throw std::invalid_argument("sensing plan: unknown policy value");
}

SensingPolicy parse_sensing_policy(std::string_view name) {
  for (SensingPolicy p : {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep, SensingPolicy::bfs}) {
    if (name == to_string(p)) return p;
  }
  throw std::invalid_argument("sensing plan: unknown policy '" + std::string(name) +
                              "' (expected xy_sweep, eddy_sweep or bfs)");
}

std::vector<Vec3> sensing_points(SensingPolicy policy, Vec3 origin, double side, int blocks_per_edge) {
  switch (policy) {
    case SensingPolicy::xy_sweep:
      return xy_sweep_points(origin, side, blocks_per_edge);
    case SensingPolicy::eddy_sweep:
      return eddy_sweep_points(origin, side, blocks_per_edge);
    case SensingPolicy::bfs:
      return bfs_points(origin, side, blocks_per_edge);
  }
  throw std::invalid_argument("sensing plan: unknown policy value");
}

std::vector<Vec3> xy_sweep_points(Vec3 origin, double side, int blocks_per_edge) {
  check_sub_area(origin, side, blocks_per_edge);
  const HalfBlockFrame frame(origin, side, blocks_per_edge);
  const int m = blocks_per_edge;
  std::vector<Vec3> points;
  points.reserve(block_count(m));
  for (int row = 0; row < m; ++row) {
    for (int i = 0; i < m; ++i) {
      const int col = row % 2 == 0 ? i : m - 1 - i;
      points.push_back(frame.block_centre(col, row));
    }
  }
  return points;
}

std::vector<Vec3> eddy_sweep_points(Vec3 origin, double side, int blocks_per_edge) {
  check_sub_area(origin, side, blocks_per_edge);
  const HalfBlockFrame frame(origin, side, blocks_per_edge);
  const int m = blocks_per_edge;
  std::vector<Vec3> points;
  points.reserve(block_count(m));
  // Ring k spans blocks lo..hi on both axes. Each side stops one short of its
  // corner, which the next side starts from, so every block appears once; the
  // last -y side stops above (lo, lo) and ends next to the inner ring's start.
  for (int lo = 0, hi = m - 1; lo <= hi; ++lo, --hi) {
    if (lo == hi) {
      points.push_back(frame.block_centre(lo, lo));
      break;
    }
    for (int c = lo; c < hi; ++c) points.push_back(frame.block_centre(c, lo));
    for (int r = lo; r < hi; ++r) points.push_back(frame.block_centre(hi, r));
    for (int c = hi; c > lo; --c) points.push_back(frame.block_centre(c, hi));
    for (int r = hi; r > lo; --r) points.push_back(frame.block_centre(lo, r));
  }
  return points;
}

std::vector<Vec3> bfs_points(Vec3 origin, double side, int blocks_per_edge) {
  check_sub_area(origin, side, blocks_per_edge);
  const int m = blocks_per_edge;
  if ((m & (m - 1)) != 0) {
    throw std::invalid_argument("sensing plan: bfs needs a power-of-two number of blocks per edge, got " +
                                std::to_string(m));
  }
  const HalfBlockFrame frame(origin, side, m);
  // Expanding each square of one depth into its four quadrants, in order,
  // reproduces the order in which Table 1's recursion reaches that depth;
  // emitting depth by depth is what makes it breadth-first.
  struct Square {
    long long col, row;  // lower-left corner, in finest blocks
  };
  std::vector<Vec3> points;
  points.reserve((4 * block_count(m) - 1) / 3);
  std::vector<Square> squares{{0, 0}};
  for (long long size = m;; size /= 2) {
    for (const Square& s : squares) points.push_back(frame.at(2 * s.col + size, 2 * s.row + size));
    if (size == 1) break;
    const long long half = size / 2;
    std::vector<Square> children;
    children.reserve(4 * squares.size());
    for (const Square& s : squares) {
      children.push_back({s.col, s.row});
      children.push_back({s.col + half, s.row});
      children.push_back({s.col + half, s.row + half});
      children.push_back({s.col, s.row + half});
    }
    squares = std::move(children);
  }
  return points;
}

}  // namespace covernet::core
