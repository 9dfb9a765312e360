#include "ropeway/planner/rope_plan.hpp"

#include <cmath>
#include <utility>

namespace covernet::core {

double rope_length(const RopePlan& plan, const Rope& rope) {
  return distance(plan.merged_points.at(rope.a).position, plan.merged_points.at(rope.b).position);
}

std::size_t other_end(const Rope& rope, std::size_t v) { return rope.a == v ? rope.b : rope.a; }

std::vector<std::vector<std::size_t>> ropes_through(const RopePlan& plan) {
  std::vector<std::vector<std::size_t>> through(plan.merged_points.size());
  for (std::size_t e = 0; e < plan.ropes.size(); ++e) {
    through.at(plan.ropes[e].a).push_back(e);
    if (plan.ropes[e].b != plan.ropes[e].a) through.at(plan.ropes[e].b).push_back(e);
  }
  return through;
}

std::size_t add_merged_point(RopePlan& plan, Vec3 position, std::vector<std::size_t> members) {
  plan.merged_points.push_back({position, std::move(members)});
  return plan.merged_points.size() - 1;
}

void join_within_rope_limit(RopePlan& plan, std::size_t a, std::size_t b, double l_max) {
  const Vec3 pa = plan.merged_points.at(a).position;
  const Vec3 pb = plan.merged_points.at(b).position;
  const double d = distance(pa, pb);
  // The paper puts one empty midpoint on a rope over l_max; a gap over 2 l_max
  // needs more, so the segment is cut into the fewest equal pieces that fit.
  const auto pieces = d <= l_max ? 1.0 : std::ceil(d / l_max);
  std::size_t previous = a;
  for (int i = 1; i < static_cast<int>(pieces); ++i) {
    const double f = i / pieces;
    const std::size_t mid = add_merged_point(plan, pa + f * (pb - pa));
    plan.ropes.push_back({previous, mid});
    previous = mid;
  }
  plan.ropes.push_back({previous, b});
}

}  // namespace covernet::core
