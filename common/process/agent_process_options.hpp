#pragma once
// The command line every agent process takes, whatever its mission kind:
// which scenario, which agent, where the run folder is, the clock mode, and
// for a ground station where to serve the dashboard.

#include <filesystem>
#include <optional>
#include <string>

#include "core/dashboard/http_address.hpp"
#include "core/dtn/ack_timeout.hpp"
#include "dds/lockstep_agent_host.hpp"

namespace covernet::process {

struct AgentProcessOptions {
  std::string role;  // from the main: one of core/step/agent_roles.hpp
  std::string scenario_path;
  std::string id;
  std::string run_dir;
  dds::ClockMode clock_mode = dds::ClockMode::lockstep;
  double rate = 1.0;                      // real time: sim seconds per wall second, as the clock ticks
  std::optional<core::HttpAddress> http;  // ground station only
  double linger_s = 0.0;                  // ground station only
  // Model the links' packet_loss and bandwidth as delivery delays (the
  // launcher sets it when the processes share one network, i.e. not --netns).
  bool model_transport = false;

  std::filesystem::path stores() const { return std::filesystem::path(run_dir) / "stores"; }
  // In real time the hops measure their links' round trips (a step is
  // dt / rate of wall time); in lockstep nullopt: the scenario's fixed timeout.
  std::optional<core::MeasuredAckTimeout> measured_ack_timeout(std::uint64_t fixed_steps, double dt) const;
};

// Fills `out` from argv. Returns an exit code when the process must end now
// (--help: 0; a bad flag: 2, with the reason printed), else nullopt.
std::optional<int> parse_agent_process_options(int argc, char** argv, const char* role,
                                               AgentProcessOptions& out);

}  // namespace covernet::process
