#include "ropeway/planner/plan_checker.hpp"

#include <cstdint>
#include <sstream>
#include <vector>

namespace covernet::core {

namespace {
// Kuhn's augmenting paths over (non-empty merged point -> rope through it),
// iterative so a long chain cannot exhaust the stack.
std::size_t max_pairing(std::size_t m, const std::vector<std::vector<std::size_t>>& ropes_at,
                        const std::vector<bool>& needs, std::size_t rope_count) {
  constexpr std::size_t kFree = static_cast<std::size_t>(-1);
  std::vector<std::size_t> owner(rope_count, kFree);
  std::vector<std::uint32_t> seen(rope_count, 0);
  std::uint32_t stamp = 0;
  std::size_t paired = 0;
  for (std::size_t root = 0; root < m; ++root) {
    if (!needs[root]) continue;
    ++stamp;
    // Depth-first search for a free rope; stack of (merged point, next rope slot).
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    std::vector<std::size_t> via;  // rope taken at each level
    bool found = false;
    while (!stack.empty() && !found) {
      auto& [v, slot] = stack.back();
      if (slot == ropes_at[v].size()) {
        stack.pop_back();
        if (!via.empty()) via.pop_back();
        continue;
      }
      const std::size_t e = ropes_at[v][slot++];
      if (seen[e] == stamp) continue;
      seen[e] = stamp;
      via.push_back(e);
      if (owner[e] == kFree) {
        found = true;
      } else {
        stack.emplace_back(owner[e], 0);
      }
    }
    if (!found) continue;
    // Flip along the path: level i's merged point takes via[i].
    for (std::size_t i = 0; i < via.size(); ++i) owner[via[i]] = stack[i].first;
    ++paired;
  }
  return paired;
}
}  // namespace

std::vector<std::string> check_plan(const std::vector<Vec3>& points, const RopeParameters& params,
                                    const RopePlan& plan) {
  std::vector<std::string> problems;
  const auto say = [&](const auto&... parts) {
    std::ostringstream m;
    (m << ... << parts);
    problems.push_back(m.str());
  };
  const std::size_t m = plan.merged_points.size();
  std::vector<std::vector<std::size_t>> ropes_at(m);
  for (std::size_t e = 0; e < plan.ropes.size(); ++e) {
    const Rope& r = plan.ropes[e];
    if (r.a >= m || r.b >= m || r.a == r.b) {
      say("rope ", e, " must join two distinct merged points, joins ", r.a, " and ", r.b);
      continue;
    }
    const double len = distance(plan.merged_points[r.a].position, plan.merged_points[r.b].position);
    if (len > params.lmax + kPlanTolerance)
      say("rope ", e, " is ", len, " m long, over l_max = ", params.lmax);
    ropes_at[r.a].push_back(e);
    ropes_at[r.b].push_back(e);
  }
  std::vector<int> owner_count(points.size(), 0);
  const double radius = params.q * params.rd;
  for (std::size_t v = 0; v < m; ++v) {
    for (std::size_t s : plan.merged_points[v].members) {
      if (s >= points.size()) {
        say("merged point ", v, " lists monitoring point ", s, ", which does not exist");
        continue;
      }
      ++owner_count[s];
      const double d = distance(points[s], plan.merged_points[v].position);
      if (d > radius + kPlanTolerance) {
        say("monitoring point ", s, " is ", d, " m from its merged point ", v, ", over q*r_d = ", radius);
      }
    }
  }
  for (std::size_t s = 0; s < points.size(); ++s) {
    if (owner_count[s] != 1)
      say("monitoring point ", s, " belongs to ", owner_count[s], " merged points, not 1");
  }
  std::vector<bool> non_empty(m, false);
  std::size_t needing = 0;
  for (std::size_t v = 0; v < m; ++v) {
    if (plan.merged_points[v].members.empty()) continue;
    non_empty[v] = true;
    ++needing;
    if (ropes_at[v].size() < 2) say("merged point ", v, " has ", ropes_at[v].size(), " ropes, needs >= 2");
  }
  const std::size_t paired = max_pairing(m, ropes_at, non_empty, plan.ropes.size());
  if (paired < needing) {
    say("only ", paired, " of ", needing, " non-empty merged points can be paired with a rope of their own");
  }
  return problems;
}

}  // namespace covernet::core
