#include "ropeway/planner/seed_distances.hpp"

#include <algorithm>

namespace covernet::core {

SeedDistances::SeedDistances(const std::vector<Vec3>& points, const PointGrid& grid, std::size_t first_seed)
    : points_(&points), grid_(&grid), d2_(points.size()) {
  const Vec3 s = points[first_seed];
  for (std::size_t i = 0; i < points.size(); ++i) d2_[i] = dot(points[i] - s, points[i] - s);
  const std::size_t blocks = (points.size() + kBlock - 1) / kBlock;
  block_sum_.assign(blocks, 0.0);
  block_max_.assign(blocks, 0.0);
  is_dirty_.assign(blocks, 0);
  for (std::size_t b = 0; b < blocks; ++b) refresh_block(b);
}

void SeedDistances::refresh_block(std::size_t b) {
  const std::size_t end = std::min(d2_.size(), (b + 1) * kBlock);
  double sum = 0.0, most = 0.0;
  for (std::size_t i = b * kBlock; i < end; ++i) {
    sum += d2_[i];
    most = std::max(most, d2_[i]);
  }
  block_sum_[b] = sum;
  block_max_[b] = most;
}

void SeedDistances::add_seed(std::size_t seed) {
  const Vec3 s = (*points_)[seed];
  const double most = *std::max_element(block_max_.begin(), block_max_.end());
  // Rings nearest first: once every unseen point is at least as far as the
  // largest distance in the table, none of them can get nearer.
  const std::int64_t last = grid_->last_ring(s);
  for (std::int64_t ring = 0; ring <= last; ++ring) {
    grid_->for_each_in_ring(s, ring, [&](std::size_t i, double d2) {
      if (d2 < d2_[i]) {
        d2_[i] = d2;
        const std::size_t b = i / kBlock;
        if (is_dirty_[b] == 0) {
          is_dirty_[b] = 1;
          dirty_.push_back(b);
        }
      }
    });
    const double clear = grid_->ring_clearance(s, ring);
    if (clear * clear > most) break;
  }
  for (std::size_t b : dirty_) {
    refresh_block(b);
    is_dirty_[b] = 0;
  }
  dirty_.clear();
}

double SeedDistances::total_in_order() const {
  double total = 0.0;
  for (double d : d2_) total += d;
  return total;
}

std::size_t SeedDistances::draw_in_order(double u) const {
  for (std::size_t i = 0; i < d2_.size(); ++i) {
    if (u < d2_[i]) return i;
    u -= d2_[i];
  }
  return d2_.size() - 1;
}

double SeedDistances::total_by_blocks() const {
  double total = 0.0;
  for (double s : block_sum_) total += s;
  return total;
}

std::size_t SeedDistances::draw_by_blocks(double u) const {
  for (std::size_t b = 0; b < block_sum_.size(); ++b) {
    if (!(u < block_sum_[b])) {
      u -= block_sum_[b];
      continue;
    }
    const std::size_t end = std::min(d2_.size(), (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) {
      if (u < d2_[i]) return i;
      u -= d2_[i];
    }
  }
  return d2_.size() - 1;
}

}  // namespace covernet::core
