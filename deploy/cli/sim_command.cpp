#include "sim_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "core/mission/area_simulation.hpp"
#include "core/mission/mission_kind.hpp"
#include "core/scenario/scenario_error.hpp"
#include "exit_codes.hpp"
#include "ropeway_run_output.hpp"
#include "scatter_run_output.hpp"
#include "summary_printer.hpp"

namespace covernet::cli {

namespace {
struct SimOptions {
  std::string scenario;
  std::string out;
  bool every_step = false;
  bool memory_stores = false;
  bool quiet = false;
};

int run_sim(const SimOptions& o) {
  core::AreaScenario scenario;
  try {
    const core::MissionKind kind = core::read_mission_kind_file(o.scenario);
    if (kind == core::MissionKind::scatter) {
      return run_scatter_sim({o.scenario, o.out, o.every_step, o.memory_stores, o.quiet});
    }
    if (kind == core::MissionKind::ropeway) {
      return run_ropeway_sim({o.scenario, o.out, o.every_step, o.memory_stores, o.quiet});
    }
    scenario = core::load_area_scenario_file(o.scenario);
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
  if (!o.quiet) {
    options.progress = [last = -1.0](const core::RunProgress& p) mutable {
      if (p.time - last < 2000.0) return;
      last = p.time;
      std::fprintf(stderr, "\r  sim t = %8.1f s  (%llu steps executed)", p.time,
                   static_cast<unsigned long long>(p.steps_executed));
    };
  }
  const core::SimulationResult result = core::simulate_area(scenario, options);
  if (!o.quiet) std::fprintf(stderr, "\n");
  core::write_run_folder(o.out, result.summary, result.timeline);
  print_summary(std::cout, result.summary, o.out);
  return kExitOk;
}
}  // namespace

void register_sim_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SimOptions>();
  CLI::App* sim = app.add_subcommand("sim", "Run a mission (area, scatter or ropeway) in one process (the reference)");
  sim->add_option("scenario", options->scenario, "Scenario file (YAML; its kind says area, scatter or ropeway)")->required();
  sim->add_option("--out", options->out, "Run folder to write")->required();
  sim->add_flag("--every-step", options->every_step,
                "Execute every step instead of skipping idle stretches (same result, slower)");
  sim->add_flag("--memory-stores", options->memory_stores,
                "Keep bundle stores in memory instead of SQLite files");
  sim->add_flag("-q,--quiet", options->quiet, "No progress line");
  sim->callback([options, &exit_code] { exit_code = run_sim(*options); });
}

}  // namespace covernet::cli
