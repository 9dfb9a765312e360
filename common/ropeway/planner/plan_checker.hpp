#pragma once
// The independent checker of the rope-placement constraints
// (docs/model.md#rope-placement). It shares no code with
// the planners (its own pairing search included), so a planner bug cannot
// hide behind a checker that reasons the same way. Every plan written by the
// CLI and every plan in the tests goes through it.

#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

// Slack for rounding in distance comparisons [m].
inline constexpr double kPlanTolerance = 1e-9;

// One message per broken constraint instance (empty: the plan is legal):
// ropes join two distinct existing merged points and are at most l_max long;
// every monitoring point belongs to exactly one merged point, within q·r_d of
// it; every non-empty merged point has at least two ropes and a rope of its
// own (a pairing of non-empty merged points with distinct ropes through them exists).
std::vector<std::string> check_plan(const std::vector<Vec3>& points, const RopeParameters& params,
                                    const RopePlan& plan);

}  // namespace covernet::core
