#pragma once
// What `covernet sim` was asked, the same for every mission kind, and the
// set-up each kind's simulation shares before it runs.

#include <cstddef>
#include <string>

#include "core/mission/simulation_options.hpp"

namespace covernet::cli {

struct SimOptions {
  std::string scenario;
  std::string out;
  bool every_step = false;
  bool memory_stores = false;
  bool quiet = false;
  bool force = false;      // replace an existing --out (an earlier run folder)
  bool event_log = false;  // record <out>/dashboard/events.jsonl
};

// Says where the agents' stores go (<out>/stores,
// or memory) and whether idle steps are skipped.
core::SimulationOptions prepare_simulation(const SimOptions& options);

// One process has nothing to kill or freeze: says on stderr that the
// scenario's `count` faults are ignored (nothing for none).
void note_ignored_faults(std::size_t count);

}  // namespace covernet::cli
