#pragma once
// The paper's baseline (§5, docs/model.md#rope-placement): k-means with k raised from 1 until every
// cluster has all its members within q·r_d of its centroid; the centroids are
// joined by a minimum spanning tree (which also minimises the longest rope),
// ropes over l_max are cut by empty merged points, and the shared completion
// adds the ropes the pairing needs. Each k gets `restarts` k-means++ seedings
// from a fixed seed; the feasible one with the least squared error is kept.
// The search starts at a lower bound no feasible k is below; over 1,000
// points k is bracketed instead of raised one at a time (docs/ropeway.md,
// "Large maps").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

struct KmeansOptions {
  std::uint64_t seed = 1;
  int restarts = 10;         // >= 1
  int max_iterations = 100;  // Lloyd iterations per restart
  unsigned threads = 0;      // workers for the seedings (0: one per core); no effect on the plan
};

struct KmeansPlan {
  RopePlan plan;
  std::size_t k = 0;  // clusters used
};

// One k-means run (k-means++ seeding from `seed`, Lloyd to convergence):
// the cluster of each point, clusters numbered 0..k-1 (some may be empty).
std::vector<std::size_t> kmeans_clusters(const std::vector<Vec3>& points, std::size_t k, std::uint64_t seed,
                                         int max_iterations);

// points must not be empty.
KmeansPlan plan_kmeans(const std::vector<Vec3>& points, const RopeParameters& params,
                       const KmeansOptions& options = {});

}  // namespace covernet::core
