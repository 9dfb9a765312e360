#include "core/mscr/mscr_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace covernet::core {

namespace {
std::vector<double> uniform_weights(int depth) {
  if (depth < 1 || depth > BlockGrid::kMaxDepth) {
    throw std::invalid_argument("mscr: depth must be in [1, " + std::to_string(BlockGrid::kMaxDepth) +
                                "], got " + std::to_string(depth));
  }
  return std::vector<double>(static_cast<std::size_t>(depth), 1.0 / depth);
}

void check_weights(int depth, const std::vector<double>& weights) {
  if (weights.size() != static_cast<std::size_t>(depth)) {
    throw std::invalid_argument("mscr: need one weight per level (" + std::to_string(depth) + "), got " +
                                std::to_string(weights.size()));
  }
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw std::invalid_argument("mscr: level weights must be finite and >= 0");
    }
  }
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (std::abs(sum - 1.0) > 1e-9) {
    throw std::invalid_argument("mscr: level weights must sum to 1, got " + std::to_string(sum));
  }
}
}  // namespace

MscrAccumulator::MscrAccumulator(int depth) : MscrAccumulator(depth, uniform_weights(depth)) {}

MscrAccumulator::MscrAccumulator(int depth, std::vector<double> weights)
    : depth_(depth), weights_(std::move(weights)) {
  if (depth < 1 || depth > BlockGrid::kMaxDepth) uniform_weights(depth);  // throws
  check_weights(depth_, weights_);
  uniform_ = std::all_of(weights_.begin(), weights_.end(), [&](double w) { return w == weights_.front(); });
  sensed_.resize(static_cast<std::size_t>(depth_) + 1);
  sensed_count_.assign(static_cast<std::size_t>(depth_) + 1, 0);
  for (int level = 1; level <= depth_; ++level) {
    sensed_[level].assign(BlockGrid::blocks_at(level), 0);
  }
}

bool MscrAccumulator::add(BlockIndex finest) {
  if (finest.level != depth_ || finest.col >= BlockGrid::blocks_per_edge(depth_) ||
      finest.row >= BlockGrid::blocks_per_edge(depth_)) {
    throw std::out_of_range("mscr: block is not a finest-level block of this grid");
  }
  bool is_new = false;
  for (BlockIndex b = finest; b.level >= 1; b = BlockGrid::parent(b)) {
    std::uint8_t& flag = sensed_[b.level][BlockGrid::linear(b)];
    if (flag) break;  // every ancestor of a sensed block is sensed already
    flag = 1;
    is_new = true;
    ++sensed_count_[b.level];
  }
  if (is_new) mscr_ = recompute_from_counts();
  return is_new;
}

double MscrAccumulator::recompute_from_counts() const {
  // From the counts, not by accumulating increments: a full grid then gives
  // exactly 1, and the value never drifts with the number of updates.
  double q = 0.0;
  if (uniform_) {
    for (int level = 1; level <= depth_; ++level) q += level_ratio(level);
    return q / depth_;
  }
  for (int level = 1; level <= depth_; ++level) q += weights_[level - 1] * level_ratio(level);
  return q;
}

double MscrAccumulator::level_ratio(int level) const {
  if (level < 1 || level > depth_) throw std::out_of_range("mscr: level out of range");
  return static_cast<double>(sensed_count_[level]) / static_cast<double>(BlockGrid::blocks_at(level));
}

std::vector<double> MscrAccumulator::level_ratios() const {
  std::vector<double> r;
  r.reserve(static_cast<std::size_t>(depth_));
  for (int level = 1; level <= depth_; ++level) r.push_back(level_ratio(level));
  return r;
}

double naive_mscr(int depth, const std::vector<BlockIndex>& sensed_finest,
                  const std::vector<double>& weights) {
  double q = 0.0;
  for (int level = 1; level <= depth; ++level) {
    // A level-i block is sensed iff some sensed finest block lies inside it.
    const int shift = depth - level;
    std::set<std::pair<std::uint32_t, std::uint32_t>> sensed;
    for (const BlockIndex& b : sensed_finest) sensed.insert({b.col >> shift, b.row >> shift});
    q += weights[level - 1] * static_cast<double>(sensed.size()) /
         static_cast<double>(BlockGrid::blocks_at(level));
  }
  return q;
}

}  // namespace covernet::core
