#pragma once
// A grid-bucket index of fixed points (the scatter candidates) for the two
// queries local SMI asks per node: every point within a radius, and the
// nearest point a predicate accepts, lowest index on a tie, exactly as
// ScatterGp::nearest_unselected's linear scan decides it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "scatter/planner/rbf_kernel.hpp"

namespace covernet::core {

class PointBuckets {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // Square buckets of side `bucket` (> 0) over the points' bounding box.
  // Throws std::invalid_argument for no points or a bad bucket side.
  PointBuckets(const std::vector<ScatterPoint>& points, double bucket);

  // The points with |p - q| <= radius, ascending by index.
  void within(const ScatterPoint& q, double radius, std::vector<std::size_t>& out) const;

  // The accepted point nearest q (lowest index among equal squared
  // distances), or npos if accept(i) holds for none.
  template <class Accept>
  std::size_t nearest(const ScatterPoint& q, const Accept& accept) const;

 private:
  long bucket_x(double x) const { return clamp_bucket((x - x0_) / side_, nx_); }
  long bucket_y(double y) const { return clamp_bucket((y - y0_) / side_, ny_); }
  static long clamp_bucket(double f, long n) {
    if (!(f > 0.0)) return 0;
    if (!(f < static_cast<double>(n))) return n - 1;
    return static_cast<long>(f);
  }
  template <class Visit>
  void visit_bucket(long ix, long iy, const Visit& visit) const {
    const auto b = static_cast<std::size_t>(iy * nx_ + ix);
    for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) visit(ids_[k]);
  }

  const std::vector<ScatterPoint>* points_;
  double side_;
  double x0_, y0_, x1_, y1_;  // the points' bounding box
  long nx_, ny_;
  std::vector<std::size_t> start_;  // bucket b holds ids_[start_[b] .. start_[b + 1])
  std::vector<std::size_t> ids_;    // ascending within a bucket
};

template <class Accept>
std::size_t PointBuckets::nearest(const ScatterPoint& q, const Accept& accept) const {
  // Rings of buckets around the bucket of q's projection q' onto the box. A
  // point in a ring beyond r is more than r * side from q' along one axis,
  // and |q - c|^2 >= |q - q'|^2 + |q' - c|^2 for every c in the box, so once
  // the best squared distance is below that bound (with a margin far above
  // rounding) no unvisited point can tie or win.
  const ScatterPoint projected(std::clamp(q.x(), x0_, x1_), std::clamp(q.y(), y0_, y1_));
  const double outside2 = (q - projected).squaredNorm();
  const long cx = bucket_x(projected.x()), cy = bucket_y(projected.y());
  const long rings = std::max(nx_, ny_);
  std::size_t best = npos;
  double best_d = std::numeric_limits<double>::infinity();
  const auto consider = [&](std::size_t i) {
    if (!accept(i)) return;
    const double d = ((*points_)[i] - q).squaredNorm();
    if (d < best_d || (d == best_d && i < best)) {
      best = i;
      best_d = d;
    }
  };
  for (long r = 0; r <= rings; ++r) {
    for (long iy = std::max(0L, cy - r); iy <= std::min(ny_ - 1, cy + r); ++iy) {
      const bool edge_row = iy == cy - r || iy == cy + r;
      const long step = edge_row ? 1 : 2 * r;
      for (long ix = cx - r; ix <= cx + r; ix += std::max(step, 1L)) {
        if (ix >= 0 && ix < nx_) visit_bucket(ix, iy, consider);
      }
    }
    const double reach = static_cast<double>(r) * side_;
    if (best != npos && best_d < (outside2 + reach * reach) * (1.0 - 1e-12)) break;
  }
  return best;
}

}  // namespace covernet::core
