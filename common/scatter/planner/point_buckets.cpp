#include "scatter/planner/point_buckets.hpp"

#include <stdexcept>

namespace covernet::core {

PointBuckets::PointBuckets(const std::vector<ScatterPoint>& points, double bucket)
    : points_(&points), side_(bucket) {
  if (points.empty()) throw std::invalid_argument("PointBuckets: no points");
  if (!(bucket > 0.0) || !std::isfinite(bucket)) throw std::invalid_argument("PointBuckets: bad bucket side");
  x0_ = x1_ = points.front().x();
  y0_ = y1_ = points.front().y();
  for (const auto& p : points) {
    x0_ = std::min(x0_, p.x());
    x1_ = std::max(x1_, p.x());
    y0_ = std::min(y0_, p.y());
    y1_ = std::max(y1_, p.y());
  }
  nx_ = static_cast<long>((x1_ - x0_) / side_) + 1;
  ny_ = static_cast<long>((y1_ - y0_) / side_) + 1;
  const auto buckets = static_cast<std::size_t>(nx_ * ny_);
  std::vector<std::size_t> bucket_of(points.size());
  start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bucket_of[i] = static_cast<std::size_t>(bucket_y(points[i].y()) * nx_ + bucket_x(points[i].x()));
    ++start_[bucket_of[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  ids_.resize(points.size());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) ids_[fill[bucket_of[i]]++] = i;
}

void PointBuckets::within(const ScatterPoint& q, double radius, std::vector<std::size_t>& out) const {
  out.clear();
  if (!(radius >= 0.0)) return;
  const double r2 = radius * radius;
  const long ix0 = bucket_x(q.x() - radius), ix1 = bucket_x(q.x() + radius);
  const long iy0 = bucket_y(q.y() - radius), iy1 = bucket_y(q.y() + radius);
  for (long iy = iy0; iy <= iy1; ++iy) {
    for (long ix = ix0; ix <= ix1; ++ix) {
      visit_bucket(ix, iy, [&](std::size_t i) {
        if (((*points_)[i] - q).squaredNorm() <= r2) out.push_back(i);
      });
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace covernet::core
