#include "ropeway/planner/proposed_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include "ropeway/planner/merge_phase.hpp"
#include "ropeway/planner/nearest_point_index.hpp"
#include "ropeway/planner/plan_completion.hpp"
#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

double grid_cell(const RopeParameters& p) { return std::max(p.lmax + p.merge_radius(), 1e-3); }

std::size_t add_merged(RopePlan& plan, PointGrid& grid, MergeOutcome outcome) {
  for (std::size_t i : outcome.members) grid.remove(i);
  return add_merged_point(plan, outcome.position, std::move(outcome.members));
}

// The next merged point's target (§4.3): the nearest point in play within
// reach of `at`, preferring those seen at >= theta from the incoming rope.
std::size_t next_target(const PointGrid& grid, const std::vector<Vec3>& points, Vec3 at,
                        const std::optional<Vec3>& previous, const RopeParameters& p) {
  const double reach = p.lmax + p.merge_radius();
  const double cos_theta = std::cos(p.theta);
  Vec3 back{0, 0, 0};
  double back_norm = 0.0;
  if (previous) {
    back = *previous - at;
    back_norm = norm(back);
  }
  std::size_t best_any = kNone, best_angle = kNone;
  double d_any = 0.0, d_angle = 0.0;
  const auto better = [](double d2, std::size_t i, double best_d2, std::size_t best) {
    return best == kNone || d2 < best_d2 || (d2 == best_d2 && i < best);
  };
  grid.for_each_within(at, reach, [&](std::size_t i, double d2) {
    if (better(d2, i, d_any, best_any)) {
      best_any = i;
      d_any = d2;
    }
    if (back_norm > 0.0 && d2 > 0.0) {
      const double c = dot(back, points[i] - at) / (back_norm * std::sqrt(d2));
      if (c <= cos_theta + 1e-12 && better(d2, i, d_angle, best_angle)) {
        best_angle = i;
        d_angle = d2;
      }
    }
  });
  return best_angle != kNone ? best_angle : best_any;
}

RopePlan grow(const std::vector<Vec3>& points, const RopeParameters& p, std::size_t initial,
              PointGrid grid) {
  RopePlan plan;
  const double radius = p.merge_radius();
  // Main phase: merge, pick the next merged point, rope it to the current one.
  std::size_t current = add_merged(plan, grid, merge_around(points.at(initial), grid, points, radius, std::nullopt));
  std::optional<Vec3> previous;
  while (grid.in_play_count() > 0) {
    const Vec3 at = plan.merged_points[current].position;
    const std::size_t target = next_target(grid, points, at, previous, p);
    if (target == kNone) break;
    // Beyond one rope the new merged point starts on the way there, l_max out
    // (the paper's "intermediate point"): its merge radius still reaches the target.
    const Vec3 start = clamp_to_ball(points[target], at, p.lmax);
    const std::size_t next =
        add_merged(plan, grid, merge_around(start, grid, points, radius, MergeAnchor{at, p.lmax}));
    plan.ropes.push_back({current, next});
    previous = at;
    current = next;
  }
  // Leftover phase (§4.4): each point still unmerged, lowest index first, becomes
  // a merged point roped to the nearest existing one.
  NearestPointIndex index(std::max(p.lmax, 1e-3));
  for (const MergedPoint& m : plan.merged_points) index.add(m.position);
  // The mean shift can carry a merged point away from the point it started
  // at, so a point is revisited until it has been merged.
  for (std::size_t s = 0; s < points.size() && grid.in_play_count() > 0;) {
    if (!grid.in_play(s)) {
      ++s;
      continue;
    }
    const std::size_t v = add_merged(plan, grid, merge_around(points[s], grid, points, radius, std::nullopt));
    const std::size_t before = plan.merged_points.size();
    index.add(plan.merged_points[v].position);
    join_within_rope_limit(plan, v, index.nearest(plan.merged_points[v].position, v), p.lmax);
    for (std::size_t e = before; e < plan.merged_points.size(); ++e) index.add(plan.merged_points[e].position);
  }
  complete_plan(plan, p);
  return plan;
}
}  // namespace

RopePlan plan_proposed_from(const std::vector<Vec3>& points, const RopeParameters& params,
                            std::size_t initial) {
  return grow(points, params, initial, PointGrid(points, grid_cell(params)));
}

ProposedPlan plan_proposed(const std::vector<Vec3>& points, const RopeParameters& params,
                           unsigned threads) {
  if (points.empty()) throw std::invalid_argument("plan_proposed: no monitoring points");
  const PointGrid base(points, grid_cell(params));
  unsigned workers = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, points.size()));
  struct Best {
    std::size_t ropes = kNone;
    std::size_t initial = kNone;
  };
  std::vector<Best> best(workers);
  // Worker w takes initial points w, w + workers, ...; each keeps its own
  // best by (ropes, initial index), so the reduction below is order-free.
  const auto work = [&](unsigned w) {
    for (std::size_t i = w; i < points.size(); i += workers) {
      const std::size_t ropes = grow(points, params, i, base).ropes.size();
      if (ropes < best[w].ropes) best[w] = {ropes, i};
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  Best winner;
  for (const Best& b : best) {
    if (b.ropes < winner.ropes || (b.ropes == winner.ropes && b.initial < winner.initial)) winner = b;
  }
  return {grow(points, params, winner.initial, base), winner.initial};
}

}  // namespace covernet::core
