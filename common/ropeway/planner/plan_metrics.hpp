#pragma once
// The paper's evaluation figures of a plan (§5, docs/model.md#rope-placement): counts, angle
// achievement rate and movable distance c_v. Definitions as documented in
// docs/ropeway.md.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

struct PlanMetrics {
  std::size_t n_merged = 0;
  std::size_t n_ropes = 0;
  std::size_t n_cameras = 0;  // one per rope
  // Share of non-empty merged points with >= 2 ropes at which every pair of
  // ropes meets at an angle >= theta (the paper's selection rule; 1e-9 rad
  // slack so right angles on a grid count). 1 if there is no such point.
  double angle_rate = 1.0;
  // c_v over the non-empty merged points: how far a camera can travel from v
  // along any rope through v (the rope's line, not clipped at its far end,
  // as in the paper's Table 2) while every member of A(v) stays within r_d.
  double movable_mean = 0.0;
  double movable_min = 0.0;
};

// c_v for one merged point along one unit direction from it.
double movable_distance(const std::vector<Vec3>& points, const MergedPoint& v, Vec3 direction, double rd);

PlanMetrics plan_metrics(const std::vector<Vec3>& points, const RopeParameters& params, const RopePlan& plan);

}  // namespace covernet::core
