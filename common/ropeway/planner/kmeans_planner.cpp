#include "ropeway/planner/kmeans_planner.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include "ropeway/planner/plan_completion.hpp"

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

std::vector<Vec3> plus_plus_seeds(const std::vector<Vec3>& points, std::size_t k, SplitMix64& rng) {
  const std::size_t n = points.size();
  std::vector<Vec3> centres;
  centres.push_back(
      points[std::min(n - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)))]);
  std::vector<double> nearest(n);
  for (std::size_t i = 0; i < n; ++i) nearest[i] = d2(points[i], centres[0]);
  while (centres.size() < k) {
    double total = 0.0;
    for (double d : nearest) total += d;
    std::size_t pick = 0;
    if (total > 0.0) {
      double u = rng.uniform() * total;
      pick = n - 1;
      for (std::size_t i = 0; i < n; ++i) {
        if (u < nearest[i]) {
          pick = i;
          break;
        }
        u -= nearest[i];
      }
      while (nearest[pick] == 0.0 && pick > 0) --pick;  // never a point already a centre
    }
    centres.push_back(points[pick]);
    for (std::size_t i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], d2(points[i], points[pick]));
  }
  return centres;
}

struct Clustering {
  std::vector<std::size_t> cluster;
  std::vector<Vec3> centroid;
  double sse = 0.0;
};

Clustering lloyd(const std::vector<Vec3>& points, std::size_t k, std::uint64_t seed, int max_iterations) {
  SplitMix64 rng{seed};
  const std::size_t n = points.size();
  std::vector<Vec3> centres = plus_plus_seeds(points, k, rng);
  std::vector<std::size_t> cluster(n, kNone);
  for (int it = 0; it <= max_iterations; ++it) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = nearest_centre(points[i], centres);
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
}  // namespace

std::vector<std::size_t> kmeans_clusters(const std::vector<Vec3>& points, std::size_t k, std::uint64_t seed,
                                         int max_iterations) {
  return lloyd(points, k, seed, max_iterations).cluster;
}

KmeansPlan plan_kmeans(const std::vector<Vec3>& points, const RopeParameters& params,
                       const KmeansOptions& options) {
  if (points.empty()) throw std::invalid_argument("plan_kmeans: no monitoring points");
  if (options.restarts < 1) throw std::invalid_argument("plan_kmeans: restarts must be >= 1");
  const double radius = params.merge_radius();
  std::optional<Clustering> chosen;
  std::size_t k = 0;
  for (k = 1; k <= points.size() && !chosen; ++k) {
    for (int r = 0; r < options.restarts; ++r) {
      Clustering c = lloyd(points, k, restart_seed(options.seed, k, r), options.max_iterations);
      if (meets_merge_radius(points, c, radius) && (!chosen || c.sse < chosen->sse)) chosen = std::move(c);
    }
  }
  --k;
  if (!chosen) throw std::logic_error("plan_kmeans: no feasible clustering (duplicate-free k = n must be)");

  RopePlan plan;
  std::vector<std::size_t> id_of(chosen->centroid.size(), kNone);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t c = chosen->cluster[i];
    if (id_of[c] == kNone) id_of[c] = add_merged_point(plan, chosen->centroid[c]);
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
  return {std::move(plan), k};
}

}  // namespace covernet::core
