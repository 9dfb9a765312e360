#pragma once
// The ground station of a scatter mission (docs/model.md#sensor-scattering): runs the planner online.
// It commands a target to every waiting drone (in drone order, one sensor
// number after another, never a target another drone is flying to), and for
// every reported drop places the sensor at its true position in the GP and
// records the realised delta. Drops reported in one step are applied in inbox
// order before any drone is commanded, so the plan depends only on the steps
// at which messages arrive, which lockstep makes identical in sim and run.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/dtn/bundle_store.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/outbox.hpp"
#include "scatter/planner/gauss_hermite.hpp"
#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/scatter_drop.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/scatter_target_chooser.hpp"

namespace covernet::core {

struct ScatterPlannerConfig {
  std::string id = kGroundStationId;
  std::vector<std::string> drones;    // in assignment order
  std::vector<LandingModel> landing;  // one per drone
  std::vector<ScatterPoint> candidates;
  RbfKernel kernel;
  ScatterMethod method = ScatterMethod::smi;
  int sensors = 12;
  int quadrature_order = kDefaultSmiQuadratureOrder;  // when lattice_points is 0
  int lattice_points = kDefaultSmiLatticePoints;      // SMI's expectation rule (lattice_rule.hpp)
  SmiLocality smi_locality;                           // exact or local conditioning (smi_local.hpp)
  std::uint64_t seed = 1;
};

class ScatterPlannerAgent : public Agent {
 public:
  // The store keeps the planner's state (drops so far, who is busy) across a restart.
  ScatterPlannerAgent(ScatterPlannerConfig config, BundleStore& store);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

  const std::vector<ScatterDrop>& drops() const { return drops_; }
  // Drops recorded since the last call (the process appends them to scatter_run.csv).
  std::vector<ScatterDrop> take_new_drops();
  bool complete() const { return drops_.size() == static_cast<std::size_t>(config_.sensors); }
  // Wall time of each target choice since this agent started, in ms (not
  // part of its saved state: a restarted station measures afresh).
  const std::vector<double>& replan_ms() const { return replan_ms_; }

 private:
  struct Assignment {
    std::uint64_t sensor = 0;
    std::size_t target = 0;
  };
  void receive_drop(const Envelope& e, const DropReport& drop, double t);
  void command_waiting_drones(double t);
  std::string saved_state(std::uint64_t step) const;
  void restore(const std::string& state);

  ScatterPlannerConfig config_;
  BundleStore& store_;
  Outbox outbox_;
  ScatterGp gp_;
  ScatterTargetChooser chooser_;
  std::map<std::string, std::size_t> drone_index_;
  std::set<std::string> waiting_;
  std::map<std::string, Assignment> assigned_;  // drone -> the drop it is flying
  std::uint64_t next_sensor_ = 0;
  std::vector<ScatterDrop> drops_;
  std::size_t new_drops_from_ = 0;
  std::vector<double> replan_ms_;
  std::uint64_t rejected_ = 0;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
