#include "ropeway/planner/merge_phase.hpp"

#include <algorithm>

namespace covernet::core {

Vec3 clamp_to_ball(Vec3 p, Vec3 centre, double reach) {
  const double d = distance(p, centre);
  if (d <= reach || d == 0.0) return p;
  // Scale a little under the reach so rounding never lands the point outside.
  return centre + ((reach / d) * (1.0 - 1e-12)) * (p - centre);
}

MergeOutcome merge_around(Vec3 start, const PointGrid& grid, const std::vector<Vec3>& points, double radius,
                          const std::optional<MergeAnchor>& anchor) {
  constexpr int kMaxIterations = 100;
  // The mean shift moves little, so the points in play within radius + slack
  // of where the last grid query was centred are gathered once; while the
  // position stays within slack of that centre, its members are those of the
  // gathered points within radius (the same set a fresh query gives).
  const double slack = 0.5 * radius;
  std::vector<std::size_t> nearby;
  Vec3 gathered_at{0, 0, 0};
  const auto gather = [&](Vec3 pos) {
    nearby.clear();
    grid.for_each_within(pos, radius + slack, [&](std::size_t i, double) { nearby.push_back(i); });
    std::sort(nearby.begin(), nearby.end());
    gathered_at = pos;
  };
  const double r2 = radius * radius;
  const auto members_at = [&](Vec3 pos) {
    // 0.999: a margin far beyond rounding for the triangle inequality.
    if (nearby.empty() || !(distance(pos, gathered_at) <= 0.999 * slack)) gather(pos);
    std::vector<std::size_t> m;
    for (std::size_t i : nearby) {
      const Vec3 d = points[i] - pos;
      if (dot(d, d) <= r2) m.push_back(i);
    }
    return m;
  };
  Vec3 pos = anchor ? clamp_to_ball(start, anchor->position, anchor->reach) : start;
  gather(pos);
  MergeOutcome best{pos, members_at(pos)};
  std::vector<std::size_t> current = best.members;
  for (int it = 0; it < kMaxIterations && !current.empty(); ++it) {
    Vec3 sum{0, 0, 0};
    for (std::size_t i : current) sum = sum + points[i];
    Vec3 next = (1.0 / static_cast<double>(current.size())) * sum;
    if (anchor) next = clamp_to_ball(next, anchor->position, anchor->reach);
    std::vector<std::size_t> after = members_at(next);
    if (after == current) return {next, std::move(after)};  // converged: mean of its members
    pos = next;
    current = std::move(after);
    if (current.size() > best.members.size()) best = {pos, current};
  }
  return best;
}

}  // namespace covernet::core
