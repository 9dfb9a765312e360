#pragma once
// The ordered sensing points an SN visits in its square sub-area (docs/model.md#sensing-plans):
// boustrophedon sweep, inward spiral, or the paper's breadth-first recursion
// (Table 1) that visits coarse-level centres before finer ones.

#include <string_view>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

enum class SensingPolicy { xy_sweep, eddy_sweep, bfs };

std::string_view to_string(SensingPolicy policy);
// Accepts exactly "xy_sweep", "eddy_sweep", "bfs"; throws std::invalid_argument.
SensingPolicy parse_sensing_policy(std::string_view name);

// The plan caps blocks per edge so that an xy/eddy plan (m^2 points) stays a
// few hundred MB at most, whatever a config file says.
inline constexpr int kMaxPlanBlocksPerEdge = 4096;

// Sensing points for the sub-area [origin.x, origin.x + side] x [origin.y,
// origin.y + side] split into blocks_per_edge^2 finest blocks. Every point
// keeps origin.z (0 in the 2-D scenarios), so moving the origin moves the plan
// rigidly. Throws std::invalid_argument unless side is finite and > 0,
// origin is finite, 1 <= blocks_per_edge <= kMaxPlanBlocksPerEdge and, for
// bfs, blocks_per_edge is a power of two.
std::vector<Vec3> sensing_points(SensingPolicy policy, Vec3 origin, double side, int blocks_per_edge);

// Block centres, row 0 (lowest y) along +x, row 1 along -x, and so on.
std::vector<Vec3> xy_sweep_points(Vec3 origin, double side, int blocks_per_edge);
// Block centres in an inward spiral from the origin block: +x, +y, -x, -y
// along each ring, then the next ring in, starting at its lowest-x, lowest-y
// block.
std::vector<Vec3> eddy_sweep_points(Vec3 origin, double side, int blocks_per_edge);
// Depth d = 1..log2(m)+1 holds the centres of the 4^(d-1) squares of side
// side / 2^(d-1); depths come in ascending order, and within a depth the
// squares follow the recursion's quadrant order (dx,dy), (dx+W/2,dy),
// (dx+W/2,dy+H/2), (dx,dy+H/2). Only the last depth lies on block centres.
std::vector<Vec3> bfs_points(Vec3 origin, double side, int blocks_per_edge);

}  // namespace covernet::core
