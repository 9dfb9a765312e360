#include "launch/sim_options.hpp"

#include <filesystem>
#include <iostream>

#include "core/dashboard/event_log.hpp"

namespace covernet::cli {

core::SimulationOptions prepare_simulation(const SimOptions& o) {
  core::SimulationOptions options;
  if (!o.memory_stores) options.store_dir = std::filesystem::path(o.out) / "stores";
  options.skip_idle = !o.every_step;
  if (o.event_log) options.event_log = std::filesystem::path(o.out) / core::kDashboardEventLog;
  return options;
}

void note_ignored_faults(std::size_t count) {
  if (count == 0) return;
  std::cerr << "covernet sim: note: " << count
            << " fault(s) ignored: nothing dies in one process (`covernet run` injects them)\n";
}

}  // namespace covernet::cli
