#include "launch/scatter_run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/mission/run_folder.hpp"
#include "exit_codes.hpp"
#include "scatter/scatter_simulation.hpp"

namespace covernet::cli {

int run_scatter_sim(const core::ScatterScenario& scenario, const SimOptions& o) {
  note_ignored_faults(scenario.faults.size());
  const core::SimulationOptions options = prepare_simulation(o);
  const core::ScatterSimulationResult result = core::simulate_scatter(scenario, options);
  core::write_scatter_run_folder(o.out, scenario, result.summary, result.drops);
  print_scatter_summary(std::cout, result.summary, result.drops, o.out);
  return kExitOk;
}

int finish_scatter_run(const core::ScatterScenario& scenario, const std::string& out,
                       const core::RunEnd& end) {
  std::vector<core::ScatterDrop> drops;
  try {
    drops =
        core::scatter_drops_from_csv(core::read_text_file(std::filesystem::path(out) / "scatter_run.csv"));
  } catch (const std::exception& e) {
    std::cerr << "covernet run: cannot read the ground station's drops: " << e.what() << "\n";
    return kExitFailure;
  }
  core::ScatterSummary summary = core::summarize_scatter(scenario, end.agents, drops);
  core::stamp_run_end(summary, end);
  core::write_scatter_run_folder(out, scenario, summary, drops, /*write_csv=*/false);
  print_scatter_summary(std::cout, summary, drops, out);
  return kExitOk;
}

void print_scatter_summary(std::ostream& out, const core::ScatterSummary& s,
                           const std::vector<core::ScatterDrop>& drops, const std::string& dir) {
  char buf[200];
  out << "mission  " << s.scenario << " (scatter, " << s.method << ", " << s.drones << " drone"
      << (s.drones == 1 ? "" : "s") << "; " << s.mode << ", " << s.processes << " process"
      << (s.processes == 1 ? "" : "es") << ")\n";
  out << "sensor drone   target         landed              delta   cumulative       t\n";
  for (const core::ScatterDrop& d : drops) {
    std::snprintf(buf, sizeof buf, "%6llu %-6s  (%5.2f, %5.2f)  (%6.3f, %6.3f)  %8.4f  %10.4f  %7.1f\n",
                  static_cast<unsigned long long>(d.sensor + 1), d.drone.c_str(), d.target.x, d.target.y,
                  d.landed.x, d.landed.y, d.delta, d.cumulative_delta, d.t);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "drops    %llu of %d recorded, cumulative delta %.4f\n",
                static_cast<unsigned long long>(s.drops_recorded), s.sensors, s.cumulative_delta);
  out << buf;
  std::snprintf(buf, sizeof buf, "time     sim end %.1f s, %llu steps executed, wall %.2f s%s\n", s.sim_end,
                static_cast<unsigned long long>(s.steps_executed), s.wall_s,
                s.reached_time_limit ? " (stopped at time.limit)" : "");
  out << buf;
  if (s.schedule_lag) out << core::pace_line(*s.schedule_lag);
  out << "files    " << dir << "/scatter_run.csv, " << dir << "/scatter_map.svg\n";
}

}  // namespace covernet::cli
