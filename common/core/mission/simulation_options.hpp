#pragma once
// How `covernet sim` runs any mission kind in this process.

#include <filesystem>
#include <optional>

#include "core/lockstep/in_process_runner.hpp"

namespace covernet::core {

struct SimulationOptions {
  // Where each agent's store goes (<dir>/<id>.db); nullopt keeps them in memory.
  std::optional<std::filesystem::path> store_dir;
  bool skip_idle = true;
  // The dashboard's event log to record (<run>/dashboard/events.jsonl, for
  // `covernet replay`); nullopt records none.
  std::optional<std::filesystem::path> event_log;
  InProcessRunner::ProgressFn progress;
};

}  // namespace covernet::core
