#include "scatter/scatter_run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/mission/run_folder.hpp"
#include "scatter/scatter_simulation.hpp"

namespace covernet::core {

void run_scatter_sim(const ScatterScenario& scenario, const SimulationOptions& options,
                     const std::string& out) {
  const ScatterSimulationResult result = simulate_scatter(scenario, options);
  write_scatter_run_folder(out, scenario, result.summary, result.drops);
  print_scatter_summary(std::cout, result.summary, result.drops, out);
}

namespace {
std::vector<ScatterDrop> station_drops(const std::string& out) {
  try {
    return scatter_drops_from_csv(read_text_file(std::filesystem::path(out) / "scatter_run.csv"));
  } catch (const std::exception& e) {
    throw StationOutputError(std::string("cannot read the ground station's drops: ") + e.what());
  }
}

// The station's re-plan latencies; none if it made no re-plan in its last life.
ReplanLatency station_replan_latency(const std::string& out) {
  const std::filesystem::path file = std::filesystem::path(out) / kReplanLatencyFile;
  if (!std::filesystem::exists(file)) return {};
  try {
    return summarize_replan_latency(replan_samples_from_json(read_text_file(file)));
  } catch (const std::exception& e) {
    throw StationOutputError(std::string("cannot read the ground station's re-plan latencies: ") + e.what());
  }
}
}  // namespace

void finish_scatter_run(const ScatterScenario& scenario, const std::string& out, const RunEnd& end) {
  const std::vector<ScatterDrop> drops = station_drops(out);
  ScatterSummary summary = summarize_scatter(scenario, end.agents, drops);
  summary.replan = station_replan_latency(out);
  stamp_run_end(summary, end);
  write_scatter_run_folder(out, scenario, summary, drops, /*write_csv=*/false);
  print_scatter_summary(std::cout, summary, drops, out);
}

void print_scatter_summary(std::ostream& out, const ScatterSummary& s, const std::vector<ScatterDrop>& drops,
                           const std::string& dir) {
  char buf[200];
  out << "mission  " << s.scenario << " (scatter, " << s.method << ", " << s.drones << " drone"
      << (s.drones == 1 ? "" : "s") << "; " << s.mode << ", " << s.processes << " process"
      << (s.processes == 1 ? "" : "es") << ")\n";
  out << "sensor drone   target         landed              delta   cumulative       t\n";
  for (const ScatterDrop& d : drops) {
    std::snprintf(buf, sizeof buf, "%6llu %-6s  (%5.2f, %5.2f)  (%6.3f, %6.3f)  %8.4f  %10.4f  %7.1f\n",
                  static_cast<unsigned long long>(d.sensor + 1), d.drone.c_str(), d.target.x, d.target.y,
                  d.landed.x, d.landed.y, d.delta, d.cumulative_delta, d.t);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "drops    %llu of %d recorded, cumulative delta %.4f\n",
                static_cast<unsigned long long>(s.drops_recorded), s.sensors, s.cumulative_delta);
  out << buf;
  out << run_end_lines(s);
  out << "files    " << dir << "/scatter_run.csv, " << dir << "/scatter_map.svg\n";
}

}  // namespace covernet::core
