#pragma once
// The nearest of a fixed set of centres (one Lloyd iteration of the k-means
// baseline): a grid of plan-view columns searched in rings nearest first.
// Same answer as a linear scan in index order, ties to the lowest index.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/point_grid.hpp"

namespace covernet::core {

class CentreIndex {
 public:
  // `centres` must not be empty and must outlive the index; `cell` > 0.
  CentreIndex(const std::vector<Vec3>& centres, double cell);
  std::size_t nearest(Vec3 p) const;

 private:
  PointGrid grid_;
};

}  // namespace covernet::core
