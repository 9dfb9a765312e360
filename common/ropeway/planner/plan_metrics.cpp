#include "ropeway/planner/plan_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace covernet::core {

double movable_distance(const std::vector<Vec3>& points, const MergedPoint& v, Vec3 direction, double rd) {
  // |v + t·u − s|² <= r_d² holds for t in [0, b + sqrt(b² − |w|² + r_d²)], w = s − v, b = u·w.
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t s : v.members) {
    const Vec3 w = points[s] - v.position;
    const double b = dot(direction, w);
    const double disc = b * b - dot(w, w) + rd * rd;
    limit = std::min(limit, disc < 0.0 ? 0.0 : std::max(0.0, b + std::sqrt(disc)));
  }
  return limit;
}

PlanMetrics plan_metrics(const std::vector<Vec3>& points, const RopeParameters& params,
                         const RopePlan& plan) {
  PlanMetrics m;
  m.n_merged = plan.merged_points.size();
  m.n_ropes = plan.ropes.size();
  m.n_cameras = plan.ropes.size();
  const auto through = ropes_through(plan);
  std::size_t multi = 0, achieving = 0, non_empty = 0;
  double movable_sum = 0.0;
  m.movable_min = std::numeric_limits<double>::infinity();
  const double cos_theta = std::cos(params.theta - 1e-9);
  for (std::size_t v = 0; v < plan.merged_points.size(); ++v) {
    const MergedPoint& mp = plan.merged_points[v];
    if (mp.members.empty()) continue;
    ++non_empty;
    std::vector<Vec3> dirs;
    for (std::size_t e : through[v]) {
      const Vec3 d = plan.merged_points[other_end(plan.ropes[e], v)].position - mp.position;
      const double n = norm(d);
      dirs.push_back(n > 0.0 ? (1.0 / n) * d : Vec3{0, 0, 0});
    }
    double c_v = dirs.empty() ? 0.0 : std::numeric_limits<double>::infinity();
    for (const Vec3& u : dirs) c_v = std::min(c_v, movable_distance(points, mp, u, params.rd));
    movable_sum += c_v;
    m.movable_min = std::min(m.movable_min, c_v);
    if (dirs.size() < 2) continue;
    ++multi;
    bool all = true;
    for (std::size_t i = 0; i < dirs.size() && all; ++i) {
      for (std::size_t j = i + 1; j < dirs.size() && all; ++j) {
        const bool degenerate = norm(dirs[i]) == 0.0 || norm(dirs[j]) == 0.0;
        all = !degenerate && dot(dirs[i], dirs[j]) <= cos_theta + 1e-12;
      }
    }
    achieving += all ? 1 : 0;
  }
  if (multi > 0) m.angle_rate = static_cast<double>(achieving) / static_cast<double>(multi);
  if (non_empty > 0) {
    m.movable_mean = movable_sum / static_cast<double>(non_empty);
  } else {
    m.movable_min = 0.0;
  }
  return m;
}

}  // namespace covernet::core
