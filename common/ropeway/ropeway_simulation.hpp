#pragma once
// `covernet sim` for a ropeway mission: cameras, gateway and ground station
// in this process, wired by in-memory queues; a camera killed for good by the
// scenario's faults is declared lost at the step the clock of `covernet run`
// declares it (the first executed step at or after the fault's time). The
// reference that a distributed lockstep run must reproduce byte for byte.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/lockstep/in_process_runner.hpp"
#include "core/mission/simulation_options.hpp"
#include "ropeway/ropeway_scenario.hpp"
#include "ropeway/ropeway_station_agent.hpp"

namespace covernet::core {

struct RopewaySimulationResult {
  std::vector<CoverageRow> rows;  // coverage.csv
  nlohmann::json coverage;        // coverage.json
  RunResult run;
};

// Uses the options' store_dir (each agent's store in <dir>/<id>.db), skip_idle and progress.
RopewaySimulationResult simulate_ropeway(const RopewayScenario& scenario, const SimulationOptions& options);

}  // namespace covernet::core
