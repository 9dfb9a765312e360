#include "ropeway/planner/proposed_planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "ropeway/planner/merge_phase.hpp"
#include "ropeway/planner/nearest_point_index.hpp"
#include "ropeway/planner/parallel_jobs.hpp"
#include "ropeway/planner/plan_completion.hpp"
#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// Up to this many points every restart is grown (the paper's maps have 98):
// the plan is the exhaustive search's, bit for bit.
constexpr std::size_t kEveryRestartUpTo = 2000;
// Above it, 8 sqrt(n) restarts are grown in full (800 of 10,000).
constexpr double kBudgetPerRootPoint = 8.0;

// A quarter of the next-target reach: a merge query (radius q r_d) then
// scans about twice the points its ball holds, not six times, as with one
// cell per reach; the answers do not depend on the cell.
double grid_cell(const RopeParameters& p) { return std::max((p.lmax + p.merge_radius()) / 4.0, 1e-3); }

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
  // Rings of cells nearest first: once a preferred point is known and no
  // unseen cell can hold one as near, or nothing unseen is within reach, the
  // answer is final (what a scan of the whole reach ball gives, ties included).
  const double reach2 = reach * reach;
  const std::int64_t last = grid.last_ring(at);
  for (std::int64_t ring = 0; ring <= last; ++ring) {
    grid.for_each_in_ring(at, ring, [&](std::size_t i, double d2) {
      if (d2 > reach2) return;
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
    const double clear = grid.ring_clearance(at, ring);
    if (clear > reach) break;
    // Without a previous rope nothing is preferred: the nearest point is the answer.
    const std::size_t settled = back_norm > 0.0 ? best_angle : best_any;
    const double settled_d2 = back_norm > 0.0 ? d_angle : d_any;
    if (settled != kNone && clear * clear > settled_d2) break;
  }
  return best_angle != kNone ? best_angle : best_any;
}

MergeOutcome first_merge(const std::vector<Vec3>& points, const RopeParameters& p, std::size_t initial,
                         const PointGrid& grid) {
  return merge_around(points.at(initial), grid, points, p.merge_radius(), std::nullopt);
}

// Main phase (§4.3): merge, pick the next merged point, rope it to the
// current one, until no point in play is within reach. False once
// stop(ropes so far) holds. A restart's rope count only ever grows, so a
// caller can stop a restart as soon as its count so far cannot beat the best.
template <class Stop>
bool grow_main_phase(const std::vector<Vec3>& points, const RopeParameters& p, MergeOutcome first,
                     PointGrid& grid, RopePlan& plan, const Stop& stop) {
  const double radius = p.merge_radius();
  std::size_t current = add_merged(plan, grid, std::move(first));
  std::optional<Vec3> previous;
  while (grid.in_play_count() > 0) {
    if (stop(plan.ropes.size())) return false;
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
  return true;
}

// Leftover phase (§4.4): each point still unmerged, lowest index first, becomes
// a merged point roped to the nearest existing one. False once stop holds.
template <class Stop>
bool grow_leftover_phase(const std::vector<Vec3>& points, const RopeParameters& p, PointGrid& grid,
                         RopePlan& plan, const Stop& stop) {
  const double radius = p.merge_radius();
  NearestPointIndex index(std::max(p.lmax, 1e-3));
  for (const MergedPoint& m : plan.merged_points) index.add(m.position);
  // The mean shift can carry a merged point away from the point it started
  // at, so a point is revisited until it has been merged.
  for (std::size_t s = 0; s < points.size() && grid.in_play_count() > 0;) {
    if (stop(plan.ropes.size())) return false;
    if (!grid.in_play(s)) {
      ++s;
      continue;
    }
    const std::size_t v = add_merged(plan, grid, merge_around(points[s], grid, points, radius, std::nullopt));
    const std::size_t before = plan.merged_points.size();
    index.add(plan.merged_points[v].position);
    join_within_rope_limit(plan, v, index.nearest(plan.merged_points[v].position, v), p.lmax);
    for (std::size_t e = before; e < plan.merged_points.size(); ++e)
      index.add(plan.merged_points[e].position);
  }
  return true;
}

// The plan grown from a first merged point; nullopt once stop(ropes so far) holds.
template <class Stop>
std::optional<RopePlan> grow(const std::vector<Vec3>& points, const RopeParameters& p, MergeOutcome first,
                             PointGrid grid, const Stop& stop) {
  RopePlan plan;
  if (!grow_main_phase(points, p, std::move(first), grid, plan, stop)) return std::nullopt;
  if (!grow_leftover_phase(points, p, grid, plan, stop)) return std::nullopt;
  complete_plan(plan, p);
  if (stop(plan.ropes.size())) return std::nullopt;
  return plan;
}

bool never_stop(std::size_t) { return false; }

// (ropes, initial point) packed so that comparing the numbers compares the
// pairs in the planner's order: fewer ropes first, then the lower index.
std::uint64_t rank_of(std::size_t ropes, std::size_t initial) {
  return (static_cast<std::uint64_t>(ropes) << 32) | static_cast<std::uint64_t>(initial);
}

// Two restarts whose first merged points coincide (same members, hence the
// same mean, bit for bit) grow the same plan, so only the lowest index of
// each such group needs growing: the others would lose its tie.
std::vector<std::size_t> distinct_first_merges(const std::vector<MergeOutcome>& firsts) {
  using Key = std::pair<std::array<std::uint64_t, 3>, const std::vector<std::size_t>*>;
  const auto less = [](const Key& a, const Key& b) {
    return a.first != b.first ? a.first < b.first : *a.second < *b.second;
  };
  std::set<Key, decltype(less)> seen(less);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < firsts.size(); ++i) {
    const Vec3 at = firsts[i].position;
    const Key key{{std::bit_cast<std::uint64_t>(at.x), std::bit_cast<std::uint64_t>(at.y),
                   std::bit_cast<std::uint64_t>(at.z)},
                  &firsts[i].members};
    if (seen.insert(key).second) out.push_back(i);
  }
  return out;
}

// How a restart's main phase ends: the points it leaves to the leftover
// phase, then its ropes. Grown on a worker's scratch grid, whose points are
// put back afterwards.
std::pair<std::size_t, std::size_t> main_phase_reach(const std::vector<Vec3>& points, const RopeParameters& p,
                                                     MergeOutcome first, PointGrid& scratch) {
  RopePlan plan;
  grow_main_phase(points, p, std::move(first), scratch, plan, never_stop);
  const std::pair<std::size_t, std::size_t> reach{scratch.in_play_count(), plan.ropes.size()};
  for (const MergedPoint& m : plan.merged_points) {
    for (std::size_t i : m.members) scratch.put_back(i);
  }
  return reach;
}

// On a large map, the restarts worth growing in full, by two rankings of
// how their main phases end, taken in turn (skipping repeats) until the
// budget is full, so that the likely winners run first: the fewest points
// left to the leftover phase (then fewest ropes, then lowest index), and
// the lowest optimistic estimate of the final count, the main phase's ropes
// plus 0.2 per point left (the leftover phase costs 0.26-0.31 ropes per
// point on the jittered grids; then lowest index). The first ranking finds
// the winner where long chains win (q = 0.75 on the jittered grids), the
// second where the leftover phase does most of the work (q = 0.5).
std::vector<std::size_t> most_promising(const std::vector<Vec3>& points, const RopeParameters& p,
                                        const std::vector<MergeOutcome>& firsts,
                                        const std::vector<std::size_t>& restarts, const PointGrid& base,
                                        unsigned threads) {
  const unsigned workers = worker_count(threads, restarts.size());
  std::vector<PointGrid> scratch(workers, base);
  std::vector<std::pair<std::size_t, std::size_t>> reach(restarts.size());
  parallel_jobs(workers, restarts.size(), [&](unsigned w, std::size_t r) {
    reach[r] = main_phase_reach(points, p, firsts[restarts[r]], scratch[w]);
  });
  std::vector<std::size_t> by_left(restarts.size());
  for (std::size_t r = 0; r < by_left.size(); ++r) by_left[r] = r;
  std::vector<std::size_t> by_estimate = by_left;
  std::sort(by_left.begin(), by_left.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(reach[a], restarts[a]) < std::tie(reach[b], restarts[b]);
  });
  // 5 ropes + left is 5 times ropes + 0.2 left, in integers.
  const auto estimate = [&](std::size_t r) { return 5 * reach[r].second + reach[r].first; };
  std::sort(by_estimate.begin(), by_estimate.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(estimate(a), restarts[a]) < std::pair(estimate(b), restarts[b]);
  });
  const std::size_t budget = std::min(restarts.size(), proposed_restart_budget(points.size()));
  std::vector<std::size_t> chosen;
  std::vector<unsigned char> taken(restarts.size(), 0);
  for (std::size_t rank = 0; chosen.size() < budget; ++rank) {
    for (const auto* ranking : {&by_left, &by_estimate}) {
      const std::size_t r = (*ranking)[rank];
      if (taken[r] == 0 && chosen.size() < budget) {
        taken[r] = 1;
        chosen.push_back(restarts[r]);
      }
    }
  }
  return chosen;
}

// The best (fewest ropes, then lowest index) of the given restarts, grown in
// the order given. A restart stops once its rank cannot beat the best so far
// (one shared atomic); the winner is never stopped (nothing ranks below it),
// so which losers stop early depends on timing, the result does not.
std::size_t best_restart(const std::vector<Vec3>& points, const RopeParameters& p,
                         const std::vector<MergeOutcome>& firsts, const std::vector<std::size_t>& restarts,
                         const PointGrid& base, unsigned threads) {
  std::atomic<std::uint64_t> best{std::numeric_limits<std::uint64_t>::max()};
  parallel_jobs(worker_count(threads, restarts.size()), restarts.size(), [&](unsigned, std::size_t r) {
    const std::size_t i = restarts[r];
    const auto beaten = [&](std::size_t ropes) { return rank_of(ropes, i) > best.load(); };
    const auto plan = grow(points, p, firsts[i], base, beaten);
    if (!plan) return;
    const std::uint64_t rank = rank_of(plan->ropes.size(), i);
    std::uint64_t known = best.load();
    while (rank < known && !best.compare_exchange_weak(known, rank)) {
    }
  });
  return static_cast<std::size_t>(best.load() & 0xffffffffULL);
}
}  // namespace

std::size_t proposed_restart_budget(std::size_t points) {
  if (points <= kEveryRestartUpTo) return points;
  return static_cast<std::size_t>(std::ceil(kBudgetPerRootPoint * std::sqrt(static_cast<double>(points))));
}

RopePlan plan_proposed_from(const std::vector<Vec3>& points, const RopeParameters& params,
                            std::size_t initial) {
  const PointGrid grid(points, grid_cell(params));
  return *grow(points, params, first_merge(points, params, initial, grid), grid, never_stop);
}

ProposedPlan plan_proposed_exhaustive(const std::vector<Vec3>& points, const RopeParameters& params,
                                      unsigned threads) {
  if (points.empty()) throw std::invalid_argument("plan_proposed: no monitoring points");
  const PointGrid base(points, grid_cell(params));
  std::vector<std::size_t> ropes(points.size());
  parallel_jobs(worker_count(threads, points.size()), points.size(), [&](unsigned, std::size_t i) {
    ropes[i] = grow(points, params, first_merge(points, params, i, base), base, never_stop)->ropes.size();
  });
  const auto winner = static_cast<std::size_t>(std::min_element(ropes.begin(), ropes.end()) - ropes.begin());
  return {plan_proposed_from(points, params, winner), winner};
}

ProposedPlan plan_proposed(const std::vector<Vec3>& points, const RopeParameters& params, unsigned threads) {
  if (points.empty()) throw std::invalid_argument("plan_proposed: no monitoring points");
  if (points.size() >= (std::size_t{1} << 32)) throw std::invalid_argument("plan_proposed: too many points");
  const PointGrid base(points, grid_cell(params));
  std::vector<MergeOutcome> firsts(points.size());
  parallel_jobs(worker_count(threads, points.size()), points.size(),
                [&](unsigned, std::size_t i) { firsts[i] = first_merge(points, params, i, base); });
  std::vector<std::size_t> restarts = distinct_first_merges(firsts);
  if (restarts.size() > proposed_restart_budget(points.size()))
    restarts = most_promising(points, params, firsts, restarts, base, threads);
  const std::size_t winner = best_restart(points, params, firsts, restarts, base, threads);
  return {*grow(points, params, firsts[winner], base, never_stop), winner};
}

}  // namespace covernet::core
