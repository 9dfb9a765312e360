#pragma once
// `covernet sim`: an area mission with every agent in this process, wired by
// in-memory queues, each hop with its own bundle store. The reference that a
// distributed lockstep run must reproduce byte for byte.

#include "area/area_scenario.hpp"
#include "area/mission_summary.hpp"
#include "core/lockstep/in_process_runner.hpp"
#include "core/mission/simulation_options.hpp"

namespace covernet::core {

struct SimulationResult {
  MissionSummary summary;
  MscrTimeline timeline{1};
  RunResult run;
};

SimulationResult simulate_area(const AreaScenario& scenario, const SimulationOptions& options);

}  // namespace covernet::core
