#pragma once
// A plan drawn in plan view (x right, y up; z dropped): monitoring points,
// merged points (filled: non-empty, hollow: empty), ropes, and a thin link
// from each monitoring point to its merged point. Deterministic output.

#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

std::string plan_svg(const std::vector<Vec3>& points, const RopePlan& plan, const std::string& title);

}  // namespace covernet::core
