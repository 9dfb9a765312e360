#pragma once
// A scatter-drone mission (docs/model.md#sensor-scattering, issue 5): the candidate grid, the GP and
// landing model, the drones (count, speed, homes), the planner's method and
// how many sensors to drop, as read from a scenario file with `kind: scatter`.
// Loading validates every key.

#include <cstdint>
#include <string>
#include <vector>

#include "core/mission/fault.hpp"
#include "core/scenario/yaml_reader.hpp"
#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/scatter_experiment.hpp"

namespace covernet::core {

struct ScatterScenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;

  double dt = 0.5;
  double time_limit = 3600.0;

  int grid = 5;
  double spacing = 1.0;
  RbfKernel kernel;  // gamma, floor (epsilon)
  double alpha_x = 0.3;
  double alpha_y = 0.2;
  double beta = 0.01;

  ScatterMethod method = ScatterMethod::smi;
  int sensors = 12;
  int quadrature_order = kDefaultSmiQuadratureOrder;  // Gauss-Hermite, when lattice_points is 0
  int lattice_points = kDefaultSmiLatticePoints;      // SMI's expectation by this lattice (the default)
  SmiLocality smi_locality;                           // planner.smi_tolerance, planner.smi_local_from

  double speed = 1.0;               // m/s, every drone
  std::vector<ScatterPoint> homes;  // one per drone; y_init of its landing model
  std::vector<Fault> faults;        // injected by `covernet run`, ordered by time

  // uav0, uav1, ..., then the ground station (as ScatterMission starts them).
  std::vector<std::string> agent_ids() const;

  std::uint64_t limit_step() const;
  int drone_count() const { return static_cast<int>(homes.size()); }
  std::vector<ScatterPoint> candidates() const { return scatter_grid(grid, spacing); }
  LandingModel landing_model(int drone) const;
};

// Throws ScenarioError naming the key for anything invalid or unknown.
ScatterScenario load_scatter_scenario(YamlReader root);
ScatterScenario load_scatter_scenario_file(const std::string& path);

// Agent ids of a scatter mission; the ground station id is the area mission's.
std::string scatter_drone_id(int i);

}  // namespace covernet::core
