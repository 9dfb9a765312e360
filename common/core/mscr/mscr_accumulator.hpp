#pragma once
// Incremental multi-scale sensing coverage ratio (docs/model.md#mscr): Q = Σ w_i r_i with
// r_i = sensed level-i blocks / 4^i. Adding a new finest block walks up its
// ancestors only until one is already sensed, so an update is O(N) for a new
// block and O(1) for a duplicate; the grid is never rescanned. Uniform weights
// are evaluated as (1/N) Σ r_i, the paper's eq. (3), so a full grid is exactly 1.

#include <cstdint>
#include <vector>

#include "core/mscr/block_grid.hpp"

namespace covernet::core {

class MscrAccumulator {
 public:
  // Uniform weights 1/N: the paper's eq. (3).
  explicit MscrAccumulator(int depth);
  // weights[i-1] is w_i; they must be >= 0 and sum to 1 (within 1e-9).
  MscrAccumulator(int depth, std::vector<double> weights);

  // Marks the finest-level block as sensed. Returns false for a duplicate.
  bool add(BlockIndex finest);

  int depth() const { return depth_; }
  double mscr() const { return mscr_; }
  // r_i for level i in 1..depth.
  double level_ratio(int level) const;
  std::vector<double> level_ratios() const;
  std::uint64_t sensed_at(int level) const { return sensed_count_[level]; }
  bool is_sensed(BlockIndex b) const { return sensed_[b.level][BlockGrid::linear(b)] != 0; }
  const std::vector<double>& weights() const { return weights_; }

 private:
  int depth_;
  std::vector<double> weights_;                    // index level-1
  std::vector<std::vector<std::uint8_t>> sensed_;  // index level, then linear block
  std::vector<std::uint64_t> sensed_count_;        // index level
  double recompute_from_counts() const;

  double mscr_ = 0.0;
  bool uniform_ = true;
};

// Reference: Q recomputed from scratch over a set of sensed finest blocks. Used
// by tests and benchmarks to check and measure the incremental form.
double naive_mscr(int depth, const std::vector<BlockIndex>& sensed_finest,
                  const std::vector<double>& weights);

}  // namespace covernet::core
