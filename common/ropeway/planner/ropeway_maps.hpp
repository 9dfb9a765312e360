#pragma once
// The paper's two maps (§5.1, docs/model.md#rope-placement), generated deterministically; the
// committed deploy/maps/*.csv are this output (a test keeps them equal).
// Field 40 x 32 x 10.5 m: the ground rises along y from z = 0 to 10.5 m
// (a slope facing the farm land), so z = 10.5 · y / 32 for every point.

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

// Map 1: a regular grid 4 m apart in plan, 11 x 9 over x in [0, 40],
// y in [0, 32], without the corner (40, 32): 98 points.
std::vector<Vec3> ropeway_grid_map();

// Map 2: a game trail along y = 16 + 5 cos(2 pi x / 40), x in [0, 40].
// Sparse: the points of a 5 m grid (x = 0, 5, ..., 40; y = 0, 5, ..., 30)
// at least 3 m from the trail (52). Dense: the trail itself, two rows 1 m
// either side of it (2 m apart), at equal steps of arc length, as many as
// make 98 points in all (2 x 23, about 2.07 m apart along the trail).
// Dense points first, then sparse in grid order.
std::vector<Vec3> ropeway_trail_map();

// A field-scale stand-in: n points on a square 4 m grid (row by row,
// ceil(sqrt n) per row), each jittered by up to 0.5 m in x and y
// (std::mt19937_64 seed 7), on the same slope. The benchmarks' large maps.
std::vector<Vec3> ropeway_jittered_grid(std::size_t n);

}  // namespace covernet::core
