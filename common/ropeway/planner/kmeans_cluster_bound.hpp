#pragma once
// A lower bound on k for the k-means baseline: points pairwise more than
// 2 r apart can share no cluster whose members all lie within r of its
// centre, so a greedy set of such points (lowest index first) needs as many
// clusters. The baseline's search for k starts there.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

// The size of a greedy set of points pairwise more than 2 radius apart (with
// a margin far beyond rounding); 1 for one point, 0 for none. radius >= 0.
std::size_t separated_points_count(const std::vector<Vec3>& points, double radius);

}  // namespace covernet::core
