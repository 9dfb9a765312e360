#pragma once
// How a finished run went, whatever the mission kind and engine (`covernet
// sim` in one process, `covernet run` over DDS): the part of summary.json that
// is not the mission's own result. Only mode, processes and wall_s differ
// between a lockstep run and sim.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/lockstep/in_process_runner.hpp"
#include "core/lockstep/schedule_lag.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

// What every kind's summary says of the run's end (MissionSummary and
// ScatterSummary hold it as their base; ropeway's summary is built from a RunEnd).
struct RunEndFields {
  std::string mode;  // "lockstep", "realtime" or "sim"
  std::uint64_t processes = 0;
  double sim_end = 0.0;
  std::uint64_t steps_executed = 0;
  bool reached_time_limit = false;
  double wall_s = 0.0;
  std::optional<ScheduleLagSummary> schedule_lag;  // real time only: how far steps fell behind
};

struct RunEnd : RunEndFields {
  std::map<std::string, AgentCounters> agents;
};

// The end of a run in this process that began at wall_start: one process,
// sim time at its last step.
RunEnd simulated_run_end(const RunResult& run, double dt, std::chrono::steady_clock::time_point wall_start);

// Copies the end into a kind's summary; the summary's agents come from summarizing.
void stamp_run_end(RunEndFields& summary, const RunEnd& end);

// The run-end keys of summary.json: mode, processes, sim_end,
// steps_executed, reached_time_limit, wall_s and, in real time, schedule_lag.
void add_run_end_json(nlohmann::json& summary, const RunEndFields& end);

// The summary's closing lines: "time     sim end ..." and, in real time, the pace line.
std::string run_end_lines(const RunEndFields& end);

// A finished distributed run whose ground station left no readable result
// file (the run folder cannot be written), or whose results contradict
// themselves (written, marked incomplete): either way the run failed.
class StationOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace covernet::core
