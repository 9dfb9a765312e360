#pragma once
// A rope placement (docs/model.md#rope-placement): merged points (a position and the monitoring
// points that belong to it; empty ones only anchor ropes) and ropes, each
// joining two merged points and carrying one camera.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

struct MergedPoint {
  Vec3 position;
  std::vector<std::size_t> members;  // 0-based indices into the monitoring points, ascending
};

struct Rope {
  std::size_t a = 0;  // merged-point ids (indices into RopePlan::merged_points)
  std::size_t b = 0;
};

struct RopePlan {
  std::vector<MergedPoint> merged_points;
  std::vector<Rope> ropes;
};

double rope_length(const RopePlan& plan, const Rope& rope);
// The merged point at the other end of `rope` from `v`.
std::size_t other_end(const Rope& rope, std::size_t v);
// For each merged point, the ids of the ropes through it, ascending.
std::vector<std::vector<std::size_t>> ropes_through(const RopePlan& plan);

// Appends a merged point and returns its id.
std::size_t add_merged_point(RopePlan& plan, Vec3 position, std::vector<std::size_t> members = {});
// Joins a and b, first by one rope if they are at most l_max apart, else by a
// chain of ceil(d / l_max) equal ropes through empty merged points on the segment.
void join_within_rope_limit(RopePlan& plan, std::size_t a, std::size_t b, double l_max);

}  // namespace covernet::core
