#include "ropeway/planner/kmeans_cluster_bound.hpp"

#include <algorithm>

#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

std::size_t separated_points_count(const std::vector<Vec3>& points, double radius) {
  if (points.empty()) return 0;
  // Two points whose computed distance exceeds 2 r by this margin cannot
  // both pass the baseline's check |p - centre| <= r, rounding included.
  const double apart = 2.0 * radius * (1.0 + 1e-9) + 1e-9;
  // The grid holds every point; only the chosen ones are in play.
  PointGrid chosen(points, std::max(apart, 1e-3));
  for (std::size_t i = 0; i < points.size(); ++i) chosen.remove(i);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool near = false;
    chosen.for_each_within(points[i], apart, [&](std::size_t, double) { near = true; });
    if (!near) chosen.put_back(i);
  }
  return chosen.in_play_count();
}

}  // namespace covernet::core
