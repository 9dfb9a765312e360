#include "ropeway/planner/kmeans_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "ropeway/planner/centre_index.hpp"
#include "ropeway/planner/kmeans_cluster_bound.hpp"
#include "ropeway/planner/parallel_jobs.hpp"
#include "ropeway/planner/plan_completion.hpp"
#include "ropeway/planner/point_grid.hpp"
#include "ropeway/planner/seed_distances.hpp"

namespace covernet::core {

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// SplitMix64: a portable generator, so the seeding is the same on every platform.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

double d2(Vec3 a, Vec3 b) { return dot(a - b, a - b); }

std::size_t nearest_centre(Vec3 p, const std::vector<Vec3>& centres) {
  std::size_t best = 0;
  double best_d = d2(p, centres[0]);
  for (std::size_t c = 1; c < centres.size(); ++c) {
    const double d = d2(p, centres[c]);
    if (d < best_d) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

// How a seeding adds its draws: one point at a time in index order (the
// paper-size search, bit for bit as before), or by blocks (large maps).
enum class DrawOrder { kInOrder, kByBlocks };

std::vector<Vec3> plus_plus_seeds(const std::vector<Vec3>& points, std::size_t k, SplitMix64& rng,
                                  const PointGrid& grid, DrawOrder order) {
  const std::size_t n = points.size();
  std::vector<Vec3> centres;
  const std::size_t first = std::min(n - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)));
  centres.push_back(points[first]);
  SeedDistances nearest(points, grid, first);
  const bool in_order = order == DrawOrder::kInOrder;
  while (centres.size() < k) {
    const double total = in_order ? nearest.total_in_order() : nearest.total_by_blocks();
    std::size_t pick = 0;
    if (total > 0.0) {
      const double u = rng.uniform() * total;
      pick = in_order ? nearest.draw_in_order(u) : nearest.draw_by_blocks(u);
      while (nearest.at(pick) == 0.0 && pick > 0) --pick;  // never a point already a centre
    }
    centres.push_back(points[pick]);
    nearest.add_seed(pick);
  }
  return centres;
}

constexpr std::size_t kLinearCentresUpTo = 32;
// Up to this many points k is raised one at a time, as in the paper (the
// paper's maps have 98); above it k is bracketed.
constexpr std::size_t kScanEveryKUpTo = 1000;

// About the spacing of k centres spread over the points' plan-view box.
double centre_cell(const std::vector<Vec3>& points, std::size_t k) {
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), 0.0};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), 0.0};
  }
  const double area = std::max(hi.x - lo.x, 1e-3) * std::max(hi.y - lo.y, 1e-3);
  return std::max(std::sqrt(area / static_cast<double>(k)), 1e-3);
}

struct Clustering {
  std::vector<std::size_t> cluster;
  std::vector<Vec3> centroid;
  double sse = 0.0;
};

Clustering lloyd(const std::vector<Vec3>& points, std::size_t k, std::uint64_t seed, int max_iterations,
                 const PointGrid& grid, DrawOrder order) {
  SplitMix64 rng{seed};
  const std::size_t n = points.size();
  std::vector<Vec3> centres = plus_plus_seeds(points, k, rng, grid, order);
  std::vector<std::size_t> cluster(n, kNone);
  const double cell = centre_cell(points, k);
  for (int it = 0; it <= max_iterations; ++it) {
    bool changed = false;
    // Past a few dozen centres a grid finds the nearest (the same one) in
    // about constant time instead of k distances per point.
    std::optional<CentreIndex> index;
    if (k > kLinearCentresUpTo) index.emplace(centres, cell);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = index ? index->nearest(points[i]) : nearest_centre(points[i], centres);
      changed = changed || c != cluster[i];
      cluster[i] = c;
    }
    std::vector<Vec3> sum(k, Vec3{0, 0, 0});
    std::vector<std::size_t> count(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      sum[cluster[i]] = sum[cluster[i]] + points[i];
      ++count[cluster[i]];
    }
    for (std::size_t c = 0; c < k; ++c) {
      if (count[c] > 0) {
        centres[c] = (1.0 / static_cast<double>(count[c])) * sum[c];
        continue;
      }
      // An empty cluster restarts at the point worst served (lowest index on ties).
      std::size_t worst = 0;
      double worst_d = -1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = d2(points[i], centres[cluster[i]]);
        if (d > worst_d) {
          worst = i;
          worst_d = d;
        }
      }
      if (worst_d > 0.0) {
        centres[c] = points[worst];
        changed = true;
      }
    }
    if (!changed) break;
  }
  Clustering out{cluster, centres, 0.0};
  for (std::size_t i = 0; i < n; ++i) out.sse += d2(points[i], centres[cluster[i]]);
  return out;
}

bool meets_merge_radius(const std::vector<Vec3>& points, const Clustering& c, double radius) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (distance(points[i], c.centroid[c.cluster[i]]) > radius) return false;
  }
  return true;
}

std::uint64_t restart_seed(std::uint64_t seed, std::size_t k, int restart) {
  SplitMix64 mix{seed ^ (static_cast<std::uint64_t>(k) << 20) ^ static_cast<std::uint64_t>(restart)};
  return mix.next();
}

// The least-error clustering among k's seedings that has every point within
// radius of its centroid (ties: the lowest seeding), or nullopt. The
// seedings run on the workers; the choice is made in seeding order.
std::optional<Clustering> best_feasible(const std::vector<Vec3>& points, std::size_t k, double radius,
                                        const KmeansOptions& options, DrawOrder order) {
  const PointGrid grid(points, centre_cell(points, k));
  const auto seedings = static_cast<std::size_t>(options.restarts);
  std::vector<std::optional<Clustering>> runs(seedings);
  parallel_jobs(worker_count(options.threads, seedings), seedings, [&](unsigned, std::size_t r) {
    Clustering c = lloyd(points, k, restart_seed(options.seed, k, static_cast<int>(r)),
                         options.max_iterations, grid, order);
    if (meets_merge_radius(points, c, radius)) runs[r] = std::move(c);
  });
  std::optional<Clustering> chosen;
  for (auto& c : runs) {
    if (c && (!chosen || c->sse < chosen->sse)) chosen = std::move(c);
  }
  return chosen;
}

struct FeasibleK {
  std::size_t k = 0;
  Clustering clustering;
};

[[noreturn]] void no_feasible_k() {
  throw std::logic_error("plan_kmeans: no feasible clustering (duplicate-free k = n must be)");
}

// The paper's search: k raised one at a time until a seeding is feasible,
// from the lower bound (no smaller k can be), so the same k as from 1.
FeasibleK first_feasible_k(const std::vector<Vec3>& points, double radius, const KmeansOptions& options,
                           std::size_t lower) {
  for (std::size_t k = lower; k <= points.size(); ++k) {
    if (auto c = best_feasible(points, k, radius, options, DrawOrder::kInOrder)) return {k, std::move(*c)};
  }
  no_feasible_k();
}

// Large maps: k galloping up from the lower bound until feasible, then
// bisected against the last infeasible k. Feasibility is not monotone in k
// (each k has its own seedings), so the k found is feasible with k - 1 not,
// but a smaller feasible k may exist below an infeasible one.
FeasibleK bracketed_feasible_k(const std::vector<Vec3>& points, double radius, const KmeansOptions& options,
                               std::size_t lower) {
  const std::size_t n = points.size();
  std::size_t infeasible = lower - 1;  // every k below the bound is infeasible
  std::size_t k = lower, step = std::max<std::size_t>(1, lower / 8);
  std::optional<Clustering> found;
  while (!(found = best_feasible(points, k, radius, options, DrawOrder::kByBlocks))) {
    if (k == n) no_feasible_k();
    infeasible = k;
    k = std::min(n, k + step);
    step *= 2;
  }
  while (k - infeasible > 1) {
    const std::size_t mid = infeasible + (k - infeasible) / 2;
    if (auto c = best_feasible(points, mid, radius, options, DrawOrder::kByBlocks)) {
      k = mid;
      found = std::move(c);
    } else {
      infeasible = mid;
    }
  }
  return {k, std::move(*found)};
}

FeasibleK feasible_k(const std::vector<Vec3>& points, double radius, const KmeansOptions& options) {
  const std::size_t lower = std::max<std::size_t>(1, separated_points_count(points, radius));
  return points.size() <= kScanEveryKUpTo ? first_feasible_k(points, radius, options, lower)
                                          : bracketed_feasible_k(points, radius, options, lower);
}
}  // namespace

std::vector<std::size_t> kmeans_clusters(const std::vector<Vec3>& points, std::size_t k, std::uint64_t seed,
                                         int max_iterations) {
  const PointGrid grid(points, centre_cell(points, k));
  return lloyd(points, k, seed, max_iterations, grid, DrawOrder::kInOrder).cluster;
}

KmeansPlan plan_kmeans(const std::vector<Vec3>& points, const RopeParameters& params,
                       const KmeansOptions& options) {
  if (points.empty()) throw std::invalid_argument("plan_kmeans: no monitoring points");
  if (options.restarts < 1) throw std::invalid_argument("plan_kmeans: restarts must be >= 1");
  const FeasibleK found = feasible_k(points, params.merge_radius(), options);
  const Clustering& chosen = found.clustering;

  RopePlan plan;
  std::vector<std::size_t> id_of(chosen.centroid.size(), kNone);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t c = chosen.cluster[i];
    if (id_of[c] == kNone) id_of[c] = add_merged_point(plan, chosen.centroid[c]);
    plan.merged_points[id_of[c]].members.push_back(i);
  }
  // Prim's minimum spanning tree over the non-empty merged points.
  const std::size_t m = plan.merged_points.size();
  std::vector<double> link(m, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> from(m, kNone);
  std::vector<bool> in_tree(m, false);
  link[0] = 0.0;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t step = 0; step < m; ++step) {
    std::size_t u = kNone;
    for (std::size_t v = 0; v < m; ++v) {
      if (!in_tree[v] && (u == kNone || link[v] < link[u])) u = v;
    }
    in_tree[u] = true;
    if (from[u] != kNone) edges.emplace_back(from[u], u);
    for (std::size_t v = 0; v < m; ++v) {
      const double d = distance(plan.merged_points[u].position, plan.merged_points[v].position);
      if (!in_tree[v] && d < link[v]) {
        link[v] = d;
        from[v] = u;
      }
    }
  }
  for (const auto& [a, b] : edges) join_within_rope_limit(plan, a, b, params.lmax);
  complete_plan(plan, params);
  return {std::move(plan), found.k};
}

}  // namespace covernet::core
