#include "core/mission/run_end.hpp"

namespace covernet::core {

RunEnd simulated_run_end(const RunResult& run, double dt, std::chrono::steady_clock::time_point wall_start) {
  RunEnd end;
  end.mode = "sim";
  end.processes = 1;
  end.sim_end = static_cast<double>(run.last_step) * dt;
  end.steps_executed = run.steps_executed;
  end.reached_time_limit = run.reached_limit;
  end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  end.agents = run.counters;
  return end;
}

}  // namespace covernet::core
