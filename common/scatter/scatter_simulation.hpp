#pragma once
// `covernet sim` for a scatter mission: the drones and the ground station's
// planner in this process, wired by in-memory queues. The reference that a
// distributed lockstep run must reproduce byte for byte.

#include <vector>

#include "core/lockstep/in_process_runner.hpp"
#include "core/mission/simulation_options.hpp"
#include "scatter/scatter_scenario.hpp"
#include "scatter/scatter_summary.hpp"

namespace covernet::core {

struct ScatterSimulationResult {
  ScatterSummary summary;
  std::vector<ScatterDrop> drops;
  RunResult run;
};

// Uses the options' store_dir (each agent's state in <dir>/<id>.db), skip_idle and progress.
ScatterSimulationResult simulate_scatter(const ScatterScenario& scenario, const SimulationOptions& options);

}  // namespace covernet::core
