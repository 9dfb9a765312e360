#include "core/mission/run_end.hpp"

#include <cstdio>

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

void stamp_run_end(RunEndFields& summary, const RunEnd& end) { summary = end; }

void add_run_end_json(nlohmann::json& summary, const RunEndFields& end) {
  summary["mode"] = end.mode;
  summary["processes"] = end.processes;
  summary["sim_end"] = end.sim_end;
  summary["steps_executed"] = end.steps_executed;
  summary["reached_time_limit"] = end.reached_time_limit;
  summary["wall_s"] = end.wall_s;
  if (end.schedule_lag) summary["schedule_lag"] = to_json(*end.schedule_lag);
}

std::string run_end_lines(const RunEndFields& end) {
  char text[200];
  std::snprintf(text, sizeof text, "time     sim end %.1f s, %llu steps executed, wall %.2f s%s\n",
                end.sim_end, static_cast<unsigned long long>(end.steps_executed), end.wall_s,
                end.reached_time_limit ? " (stopped at time.limit)" : "");
  std::string lines = text;
  if (end.schedule_lag) lines += pace_line(*end.schedule_lag);
  return lines;
}

}  // namespace covernet::core
