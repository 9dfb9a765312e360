#pragma once
// What a finished scatter mission leaves in its run folder: summary.json,
// scatter_run.csv (one row per recorded drop) and scatter_map.svg, built the
// same way by `covernet sim` and `covernet run`. Only mode, processes and
// wall_s in summary.json differ between a lockstep run and sim.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mission/run_end.hpp"
#include "core/step/agent.hpp"
#include "scatter/planner/scatter_drop.hpp"
#include "scatter/replan_latency.hpp"
#include "scatter/scatter_scenario.hpp"

namespace covernet::core {

// The run's end (mode, processes, sim end, steps, wall time) is the base.
struct ScatterSummary : RunEndFields {
  std::string scenario;
  std::string method;
  int drones = 0;
  int sensors = 0;               // planned
  std::uint64_t drops_made = 0;  // by the drones
  std::uint64_t drops_recorded = 0;
  std::uint64_t rejected = 0;
  double cumulative_delta = 0.0;
  std::map<std::string, AgentCounters> agents;
  ReplanLatency replan;  // the ground station's target choices (wall time)
};

ScatterSummary summarize_scatter(const ScatterScenario& scenario,
                                 const std::map<std::string, AgentCounters>& agents,
                                 const std::vector<ScatterDrop>& drops);
nlohmann::json to_json(const ScatterSummary& summary);

// Writes summary.json, scatter_map.svg and (unless the ground station already
// wrote it during the run) scatter_run.csv into dir.
void write_scatter_run_folder(const std::string& dir, const ScatterScenario& scenario,
                              const ScatterSummary& summary, const std::vector<ScatterDrop>& drops,
                              bool write_csv = true);

}  // namespace covernet::core
