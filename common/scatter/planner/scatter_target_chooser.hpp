#pragma once
// The online form of the planners for a mission with one or more drones:
// picks the next target for a given drone from the GP state, never one that
// another drone is already flying to. With a single drone (nothing pending)
// it picks exactly what the Fig. 5 experiment picks: the grid centre first
// for SMI and MI, then SMI's expected gain (with that drone's landing model)
// or MI's delta, ties to the lowest index; random is uniform over the open
// candidates from its own seeded stream.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace covernet::core {

class ScatterTargetChooser {
 public:
  // One landing model per drone (its home is the model's start).
  ScatterTargetChooser(ScatterMethod method, const std::vector<ScatterPoint>& candidates,
                       const RbfKernel& kernel, const std::vector<LandingModel>& drones,
                       const std::vector<QuadratureNode>& smi_rule, std::uint64_t seed,
                       const SmiLocality& smi_locality = {});

  // Target for drone `drone` (index into the models), excluding `pending`
  // (targets of drones in flight). `sensor` is the 0-based drop number.
  // Requires an unselected candidate outside `pending`.
  std::size_t next(const ScatterGp& gp, std::size_t drone, std::size_t sensor,
                   const std::set<std::size_t>& pending);

  // The random method's generator, saved and restored with the planner.
  std::string random_state() const;
  void restore_random_state(const std::string& state);

 private:
  ScatterMethod method_;
  std::size_t centre_;
  std::vector<std::unique_ptr<SmiPlanner>> smi_;  // one per drone (empty unless smi)
  std::mt19937_64 choices_;
};

}  // namespace covernet::core
