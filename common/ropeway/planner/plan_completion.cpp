#include "ropeway/planner/plan_completion.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace covernet::core {

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

Vec3 unit(Vec3 v) {
  const double n = norm(v);
  return n > 0.0 ? (1.0 / n) * v : Vec3{0, 0, 0};
}

// Away from the existing ropes at v: opposite their mean direction, or at
// right angles in plan view if they cancel out.
Vec3 pendant_direction(const RopePlan& plan, std::size_t v, const std::vector<std::size_t>& ropes) {
  const Vec3 at = plan.merged_points[v].position;
  Vec3 sum{0, 0, 0};
  for (std::size_t e : ropes) sum = sum + unit(plan.merged_points[other_end(plan.ropes[e], v)].position - at);
  if (norm(sum) > 1e-9) return unit(-1.0 * sum);
  if (ropes.empty()) return {1, 0, 0};
  const Vec3 u = unit(plan.merged_points[other_end(plan.ropes[ropes[0]], v)].position - at);
  const Vec3 side{-u.y, u.x, 0.0};
  return norm(side) > 1e-9 ? unit(side) : Vec3{1, 0, 0};
}

void add_pendant(RopePlan& plan, std::size_t v, std::vector<std::vector<std::size_t>>& through,
                 double l_max) {
  const Vec3 dir = pendant_direction(plan, v, through[v]);
  const std::size_t end =
      add_merged_point(plan, plan.merged_points[v].position + (l_max * (1.0 - 1e-12)) * dir);
  plan.ropes.push_back({v, end});
  through.resize(plan.merged_points.size());
  through[v].push_back(plan.ropes.size() - 1);
  through[end].push_back(plan.ropes.size() - 1);
}
}  // namespace

std::vector<std::size_t> pair_ropes(const RopePlan& plan) {
  const auto through = ropes_through(plan);
  const std::size_t m = plan.merged_points.size();
  std::vector<std::size_t> rope_of(m, kNone), owner(plan.ropes.size(), kNone);
  for (std::size_t v = 0; v < m; ++v) {
    if (plan.merged_points[v].members.empty()) continue;
    for (std::size_t e : through[v]) {
      if (owner[e] == kNone) {
        owner[e] = v;
        rope_of[v] = e;
        break;
      }
    }
  }
  std::vector<std::uint32_t> seen(plan.ropes.size(), 0);
  std::uint32_t stamp = 0;
  std::function<bool(std::size_t)> augment = [&](std::size_t v) {
    for (std::size_t e : through[v]) {
      if (seen[e] == stamp) continue;
      seen[e] = stamp;
      if (owner[e] == kNone || augment(owner[e])) {
        owner[e] = v;
        rope_of[v] = e;
        return true;
      }
    }
    return false;
  };
  for (std::size_t v = 0; v < m; ++v) {
    if (plan.merged_points[v].members.empty() || rope_of[v] != kNone) continue;
    ++stamp;
    augment(v);
  }
  return rope_of;
}

void complete_plan(RopePlan& plan, const RopeParameters& params) {
  auto through = ropes_through(plan);
  const std::size_t original = plan.merged_points.size();
  for (std::size_t v = 0; v < original; ++v) {
    if (plan.merged_points[v].members.empty()) continue;
    while (through[v].size() < 2) add_pendant(plan, v, through, params.lmax);
  }
  const auto paired = pair_ropes(plan);
  for (std::size_t v = 0; v < original; ++v) {
    if (!plan.merged_points[v].members.empty() && paired[v] == kNone) {
      add_pendant(plan, v, through, params.lmax);  // its new rope is free: pair it with v
    }
  }
}

}  // namespace covernet::core
