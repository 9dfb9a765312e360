#pragma once
// `covernet sim`: an area mission with every agent in this process, wired by
// in-memory queues, each hop with its own bundle store. The reference that a
// distributed lockstep run must reproduce byte for byte.

#include <filesystem>
#include <functional>
#include <optional>

#include "core/mission/area_scenario.hpp"
#include "core/mission/in_process_runner.hpp"
#include "core/mission/mission_summary.hpp"

namespace covernet::core {

struct SimulationOptions {
  // Where each hop's store goes (<dir>/stores/<id>.db); nullopt keeps them in memory.
  std::optional<std::filesystem::path> store_dir;
  bool skip_idle = true;
  InProcessRunner::ProgressFn progress;
};

struct SimulationResult {
  MissionSummary summary;
  MscrTimeline timeline{1};
  RunResult run;
};

SimulationResult simulate_area(const AreaScenario& scenario, const SimulationOptions& options);

}  // namespace covernet::core
