#include "process/agent_process_options.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <stdexcept>

#include "core/scenario/file_readability.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::process {

std::optional<core::MeasuredAckTimeout> AgentProcessOptions::measured_ack_timeout(std::uint64_t fixed_steps,
                                                                                  double dt) const {
  if (clock_mode != dds::ClockMode::realtime) return std::nullopt;
  return core::AckTimeout::wall_clock(fixed_steps, rate, dt).measured;
}

std::optional<int> parse_agent_process_options(int argc, char** argv, const char* role,
                                               AgentProcessOptions& out) {
  out.role = role;
  std::string mode = "lockstep";
  std::string http;
  CLI::App app{std::string("covernet-") + role + ": one agent of a mission on the DDS bus"};
  app.add_option("--scenario", out.scenario_path, "Scenario file (any mission kind)")
      ->required()
      ->check(CLI::Validator([](std::string& path) { return core::unreadable_file_reason(path); }, "FILE"));
  app.add_option("--id", out.id, "Agent id in the mission (e.g. sn0, gn0, uav0, ground_station)")->required();
  app.add_option("--run-dir", out.run_dir, "Run folder: stores/ and the mission's outputs go there")
      ->required();
  app.add_option("--mode", mode, "Clock mode")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", out.rate, "Real time: sim seconds per wall second (as given to the clock)")
      ->check(CLI::PositiveNumber);
  app.add_flag(
      "--model-transport", out.model_transport,
      "Delay envelopes as the links' packet_loss and bandwidth would (processes on one network; with "
      "real links leave it off)");
  if (out.role == core::kGroundStationRole) {
    app.add_option("--http", http, "Serve the dashboard at ADDR:PORT (port 0: any free one)");
    app.add_option("--linger", out.linger_s, "Keep serving the dashboard this many seconds after the mission")
        ->check(CLI::Range(0.0, 86400.0));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  out.clock_mode = mode == "realtime" ? dds::ClockMode::realtime : dds::ClockMode::lockstep;
  if (!http.empty()) {
    try {
      out.http = core::parse_http_address(http);
    } catch (const std::invalid_argument& e) {
      std::cerr << "covernet-" << role << ": --http " << e.what() << "\n";
      return 2;
    }
  }
  return std::nullopt;
}

}  // namespace covernet::process
