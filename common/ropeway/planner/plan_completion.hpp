#pragma once
// Makes a plan meet the rope-count constraints (docs/model.md#rope-placement) the way the paper
// does ("add empty merged points and ropes, meeting theta, where ropes are
// fewer"): a non-empty merged point with fewer than two ropes, or one left
// without a rope of its own in a maximum pairing, gets a rope of length
// l_max to a new empty merged point, pointing away from its other ropes.
// Both planners finish with this, so neither gets a cheaper fix than the other.

#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

void complete_plan(RopePlan& plan, const RopeParameters& params);

// For each merged point the rope paired with it (one per non-empty merged
// point, all distinct) or SIZE_MAX where none is: a maximum bipartite
// matching by augmenting paths, greedy start.
std::vector<std::size_t> pair_ropes(const RopePlan& plan);

}  // namespace covernet::core
