#include "scatter_run_output.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/mission/mission_summary.hpp"
#include "core/mission/scatter_simulation.hpp"
#include "core/scenario/scenario_error.hpp"
#include "exit_codes.hpp"

namespace covernet::cli {

int run_scatter_sim(const ScatterSimOptions& o) {
  core::ScatterScenario scenario;
  try {
    scenario = core::load_scatter_scenario_file(o.scenario);
  } catch (const core::ScenarioError& e) {
    std::cerr << "covernet sim: " << e.located(o.scenario) << "\n";
    return kExitBadInput;
  }
  if (scenario.name.empty()) scenario.name = std::filesystem::path(o.scenario).stem().string();
  if (!scenario.faults.empty()) {
    std::cerr << "covernet sim: note: " << scenario.faults.size()
              << " fault(s) ignored: nothing dies in one process (`covernet run` injects them)\n";
  }
  core::reset_run_folder(o.out);
  core::SimulationOptions options;
  if (!o.memory_stores) options.store_dir = std::filesystem::path(o.out) / "stores";
  options.skip_idle = !o.every_step;
  const core::ScatterSimulationResult result = core::simulate_scatter(scenario, options);
  core::write_scatter_run_folder(o.out, scenario, result.summary, result.drops);
  print_scatter_summary(std::cout, result.summary, result.drops, o.out);
  return kExitOk;
}

int finish_scatter_run(const core::ScatterScenario& scenario, const std::string& out, const ScatterRunEnd& end) {
  std::vector<core::ScatterDrop> drops;
  try {
    std::ifstream in(std::filesystem::path(out) / "scatter_run.csv", std::ios::binary);
    if (!in) throw std::runtime_error("scatter_run.csv is missing");
    std::ostringstream text;
    text << in.rdbuf();
    drops = core::scatter_drops_from_csv(text.str());
  } catch (const std::exception& e) {
    std::cerr << "covernet run: cannot read the ground station's drops: " << e.what() << "\n";
    return kExitFailure;
  }
  core::ScatterSummary summary = core::summarize_scatter(scenario, end.counters, drops);
  summary.mode = end.mode;
  summary.processes = end.processes;
  summary.sim_end = end.sim_end;
  summary.steps_executed = end.steps_executed;
  summary.reached_time_limit = end.reached_limit;
  summary.wall_s = end.wall_s;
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
  out << "files    " << dir << "/scatter_run.csv, " << dir << "/scatter_map.svg\n";
}

}  // namespace covernet::cli
