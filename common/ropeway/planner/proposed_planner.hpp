#pragma once
// The paper's proposed method (§4, docs/model.md#rope-placement), read as documented in
// docs/ropeway.md: a chain of merged points grown from an initial monitoring
// point (merge phase, then the next merged point towards the nearest
// unmerged point reachable by one rope plus the merge radius, preferring an
// angle >= theta with the incoming rope), then the leftover phase, then the
// shared completion; restarted from every monitoring point, keeping the plan
// with the fewest ropes (ties: the lowest initial point index). Restarts
// whose first merged point equals a lower one's grow the same plan and are
// skipped, and a restart stops once its ropes so far cannot beat the best.
// On large maps (over 2,000 points) only a budget of restarts is grown in
// full, chosen by how their main phases end (docs/ropeway.md, "Large maps").

#include <cstddef>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

struct ProposedPlan {
  RopePlan plan;
  std::size_t initial_point = 0;  // the restart that won
};

// One restart: the plan grown from monitoring point `initial`.
RopePlan plan_proposed_from(const std::vector<Vec3>& points, const RopeParameters& params,
                            std::size_t initial);

// How many restarts plan_proposed grows in full on n points: all of them up
// to 2,000 points, else ceil(8 sqrt(n)).
std::size_t proposed_restart_budget(std::size_t points);

// The best restart, over `threads` workers (0: one per core): of every
// restart up to 2,000 points, of the budget's above. The result does not
// depend on the thread count. points must not be empty.
ProposedPlan plan_proposed(const std::vector<Vec3>& points, const RopeParameters& params,
                           unsigned threads = 0);

// The same plan by growing every restart in full: the reference that
// plan_proposed is tested and benchmarked against.
ProposedPlan plan_proposed_exhaustive(const std::vector<Vec3>& points, const RopeParameters& params,
                                      unsigned threads = 0);

}  // namespace covernet::core
