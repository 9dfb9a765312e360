#pragma once
// The k-means++ seeding's table (the baseline's seeding): every point's
// squared distance to its nearest seed so far, with sums and maxima per block
// of 64 points, so that a new seed only visits the grid cells it can still
// improve and a draw can skip whole blocks.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

class SeedDistances {
 public:
  // `grid` holds every one of `points` in play; both must outlive this.
  SeedDistances(const std::vector<Vec3>& points, const PointGrid& grid, std::size_t first_seed);

  // Lowers every point's distance to min(its distance, |p - seed|^2), the
  // same values a scan of every point gives.
  void add_seed(std::size_t seed);
  double at(std::size_t i) const { return d2_[i]; }

  // The sum of the distances, added one point at a time in index order.
  double total_in_order() const;
  // The first point whose distance exceeds what is left of u after taking
  // off every earlier point's distance, one at a time in index order (n - 1
  // if rounding leaves none): the paper-size draw.
  std::size_t draw_in_order(double u) const;
  // The sum and the draw by whole blocks first: O(n / 64) instead of O(n),
  // the same point except where rounding differs at a boundary.
  double total_by_blocks() const;
  std::size_t draw_by_blocks(double u) const;

 private:
  void refresh_block(std::size_t b);

  static constexpr std::size_t kBlock = 64;
  const std::vector<Vec3>* points_;
  const PointGrid* grid_;
  std::vector<double> d2_;
  std::vector<double> block_sum_, block_max_;
  std::vector<std::size_t> dirty_;
  std::vector<unsigned char> is_dirty_;
};

}  // namespace covernet::core
