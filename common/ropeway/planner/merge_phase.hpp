#pragma once
// The paper's merging phase (§4.2): a merged point takes every point still in
// play within q·r_d, moves to their mean, and repeats until its member set no
// longer changes. With an anchor (the merged point it is roped to) the point
// is held within l_max of the anchor, so the rope stays legal whatever the mean does.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

struct MergeOutcome {
  Vec3 position;
  std::vector<std::size_t> members;  // ascending; every one within radius of position
};

struct MergeAnchor {
  Vec3 position;
  double reach = 0.0;  // l_max
};

// Starts at `start`; members are chosen among the points in play of `grid`
// (the caller takes them out of play afterwards). Every state visited has
// its members within `radius` of its position, so the result is legal even
// if the iteration cycles (then the visited state with the most members is
// returned, the earliest on ties). Members may be empty only if no point in
// play lies within radius of start.
MergeOutcome merge_around(Vec3 start, const PointGrid& grid, const std::vector<Vec3>& points, double radius,
                          const std::optional<MergeAnchor>& anchor);

// p moved onto the ball of radius reach around centre if outside it.
Vec3 clamp_to_ball(Vec3 p, Vec3 centre, double reach);

}  // namespace covernet::core
