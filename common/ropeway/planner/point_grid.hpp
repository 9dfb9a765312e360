#pragma once
// A uniform grid of plan-view columns (x, y cells; z only in the distance)
// over a fixed point set that answers "which points still in
// play lie within r of c" and lets points leave play (once merged) in O(1):
// each cell keeps its points in play first. Copying it is a few flat arrays,
// which is what lets every restart of the planner start from a fresh copy.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

class PointGrid {
 public:
  // `points` must outlive the grid. cell > 0 is a hint; it grows when the
  // bounding box would need more than ~8 cells per point.
  PointGrid(const std::vector<Vec3>& points, double cell);

  std::size_t size() const { return points_->size(); }
  std::size_t in_play_count() const { return in_play_count_; }
  bool in_play(std::size_t i) const { return in_play_[i] != 0; }
  // Takes point i out of play; no-op if it already is.
  void remove(std::size_t i);
  // Puts point i back in play (undoes remove); no-op if it is in play. The
  // order of a cell's points may differ from before, the set does not.
  void put_back(std::size_t i);

  // Nearest-first searches: f(index, squared distance) for every point in
  // play in the cells at Chebyshev ring `ring` around c's column (ring 0:
  // c's own). Every point in play outside rings 0..ring is farther from c
  // than ring_clearance(c, ring); rings past last_ring(c) hold nothing.
  template <class F>
  void for_each_in_ring(Vec3 c, std::int64_t ring, F&& f) const {
    const std::int64_t cx = column(c.x, origin_.x), cy = column(c.y, origin_.y);
    const std::int64_t y0 = std::max<std::int64_t>(cy - ring, 0), y1 = std::min(cy + ring, ny_ - 1);
    for (std::int64_t y = y0; y <= y1; ++y) {
      const bool edge_row = y == cy - ring || y == cy + ring;
      const std::int64_t step = edge_row || ring == 0 ? 1 : 2 * ring;
      for (std::int64_t x = cx - ring; x <= cx + ring; x += step) {
        if (x < 0 || x >= nx_) continue;
        visit_cell(static_cast<std::size_t>(y * nx_ + x), c, f);
      }
    }
  }
  double ring_clearance(Vec3 c, std::int64_t ring) const {
    const auto gap = [&](double v, double o) {
      const auto k = static_cast<double>(column(v, o));
      const double lo = o + (k - static_cast<double>(ring)) * cell_;
      const double hi = o + (k + static_cast<double>(ring) + 1.0) * cell_;
      return std::min(v - lo, hi - v);
    };
    // 1e-9 m under the faces' distance, so rounding never overstates it.
    return std::max(0.0, std::min(gap(c.x, origin_.x), gap(c.y, origin_.y)) - 1e-9);
  }
  std::int64_t last_ring(Vec3 c) const {
    const std::int64_t cx = column(c.x, origin_.x), cy = column(c.y, origin_.y);
    return std::max({std::abs(cx), std::abs(cx - (nx_ - 1)), std::abs(cy), std::abs(cy - (ny_ - 1))});
  }

  // Calls f(index, squared distance) for every point in play with |p - c| <= r.
  // f must not call remove().
  template <class F>
  void for_each_within(Vec3 c, double r, F&& f) const {
    const double r2 = r * r;
    const auto lo = [&](double v, double o, std::int64_t n) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((v - o) / cell_)), 0, n - 1);
    };
    const std::int64_t x0 = lo(c.x - r, origin_.x, nx_), x1 = lo(c.x + r, origin_.x, nx_);
    const std::int64_t y0 = lo(c.y - r, origin_.y, ny_), y1 = lo(c.y + r, origin_.y, ny_);
    const std::int64_t z0 = lo(c.z - r, origin_.z, nz_), z1 = lo(c.z + r, origin_.z, nz_);
    for (std::int64_t z = z0; z <= z1; ++z) {
      for (std::int64_t y = y0; y <= y1; ++y) {
        for (std::int64_t x = x0; x <= x1; ++x) {
          const std::size_t cell = static_cast<std::size_t>((z * ny_ + y) * nx_ + x);
          const std::size_t begin = cell_start_[cell];
          const std::size_t end = begin + in_play_in_cell_[cell];
          for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = items_[k];
            const Vec3 d = (*points_)[i] - c;
            const double d2 = dot(d, d);
            if (d2 <= r2) f(i, d2);
          }
        }
      }
    }
  }

 private:
  // c's column index along one axis, unclamped (c may lie off the grid).
  std::int64_t column(double v, double o) const {
    return static_cast<std::int64_t>(std::floor((v - o) / cell_));
  }
  template <class F>
  void visit_cell(std::size_t cell, Vec3 c, F& f) const {
    const std::size_t begin = cell_start_[cell];
    const std::size_t end = begin + in_play_in_cell_[cell];
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t i = items_[k];
      const Vec3 d = (*points_)[i] - c;
      f(i, dot(d, d));
    }
  }

  const std::vector<Vec3>* points_;
  double cell_ = 1.0;
  Vec3 origin_;
  std::int64_t nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::size_t> cell_start_;       // per cell, first slot in items_
  std::vector<std::size_t> in_play_in_cell_;  // per cell, how many of its slots are in play
  std::vector<std::size_t> items_;            // point indices grouped by cell
  std::vector<std::size_t> slot_;             // per point, its position in items_
  std::vector<std::size_t> cell_of_;          // per point, its cell
  std::vector<std::uint8_t> in_play_;
  std::size_t in_play_count_ = 0;
};

}  // namespace covernet::core
