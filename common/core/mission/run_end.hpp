#pragma once
// How a finished run went, whatever the mission kind and engine (`covernet
// sim` in one process, `covernet run` over DDS): the part of summary.json that
// is not the mission's own result. Only mode, processes and wall_s differ
// between a lockstep run and sim.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/lockstep/in_process_runner.hpp"
#include "core/lockstep/schedule_lag.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

struct RunEnd {
  std::string mode;  // "lockstep", "realtime" or "sim"
  std::uint64_t processes = 0;
  double sim_end = 0.0;
  std::uint64_t steps_executed = 0;
  bool reached_time_limit = false;
  double wall_s = 0.0;
  std::map<std::string, AgentCounters> agents;
  std::optional<ScheduleLagSummary> schedule_lag;  // real time only
};

// The end of a run in this process that began at wall_start: one process,
// sim time at its last step.
RunEnd simulated_run_end(const RunResult& run, double dt, std::chrono::steady_clock::time_point wall_start);

// Copies the end into a kind's summary (MissionSummary, ScatterSummary),
// whose fields share its names; the summary's agents come from summarizing.
template <class Summary>
void stamp_run_end(Summary& summary, const RunEnd& end) {
  summary.mode = end.mode;
  summary.processes = end.processes;
  summary.sim_end = end.sim_end;
  summary.steps_executed = end.steps_executed;
  summary.reached_time_limit = end.reached_time_limit;
  summary.wall_s = end.wall_s;
  summary.schedule_lag = end.schedule_lag;
}

}  // namespace covernet::core
