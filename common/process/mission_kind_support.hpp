#pragma once
// What one mission kind gives the front door and the agent processes, so that
// neither names a kind: load its scenario, run it in one process, write a
// finished distributed run's results, and run one of its agent processes.
// Each kind implements it in common/<kind>/process/; kinds/ registers them.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "core/mission/mission_plan.hpp"
#include "core/mission/run_end.hpp"
#include "core/mission/simulation_options.hpp"
#include "process/agent_process_options.hpp"

namespace covernet::process {

// One scenario file of a kind, loaded and validated.
class LoadedMission {
 public:
  explicit LoadedMission(core::MissionPlan plan) : plan_(std::move(plan)) {}
  virtual ~LoadedMission() = default;

  const core::MissionPlan& plan() const { return plan_; }

  // `covernet sim`: runs every agent in this process into the emptied run
  // folder `out` and prints the summary on stdout (a progress line on
  // stderr unless quiet).
  virtual void simulate(const core::SimulationOptions& options, const std::string& out, bool quiet) const = 0;
  // Whether `simulate` models the scenario's faults (else they only apply to `covernet run`).
  virtual bool simulates_faults() const = 0;
  // Whether `simulate` records the dashboard's event log when options.event_log asks.
  virtual bool simulates_event_log() const { return false; }

  // After `covernet run`: turns the ground station's files in `out` and the
  // clock's end into the run folder's results and prints the summary.
  // Throws core::StationOutputError when the station's files cannot be read.
  virtual void write_run_results(const std::string& out, const core::RunEnd& end) const = 0;

  // The kind's own figures on the launcher's progress line, from the clock's
  // totals of every agent's counters (and the ground station's MSCR).
  virtual std::string progress_figures(double mscr, std::uint64_t delivered,
                                       std::uint64_t generated) const = 0;

 private:
  core::MissionPlan plan_;
};

class MissionKindSupport {
 public:
  virtual ~MissionKindSupport() = default;

  // The scenario's `kind` value.
  virtual std::string name() const = 0;

  // Throws core::ScenarioError for a bad scenario file.
  virtual std::unique_ptr<const LoadedMission> load(const std::string& path) const = 0;

  // The body of one of the kind's agent processes (options.role, options.id),
  // until the mission ends or `stop`. Throws ScenarioError, WrongAgentError
  // or std::exception (see kinds/agent_process.hpp).
  virtual void run_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop) const = 0;
};

}  // namespace covernet::process
