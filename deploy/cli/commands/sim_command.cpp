#include "commands/sim_command.hpp"

#include <iostream>
#include <memory>

#include "core/scenario/scenario_error.hpp"
#include "exit_codes.hpp"
#include "launch/area_run_output.hpp"
#include "launch/launch_plan.hpp"
#include "launch/readable_file_check.hpp"
#include "launch/ropeway_run_output.hpp"
#include "launch/scatter_run_output.hpp"
#include "launch/sim_options.hpp"

namespace covernet::cli {

namespace {
int run_sim(const SimOptions& o) {
  LaunchPlan plan;
  try {
    plan = load_launch_plan(o.scenario);
  } catch (const core::ScenarioError& e) {
    std::cerr << "covernet sim: " << e.located(o.scenario) << "\n";
    return kExitBadInput;
  }
  switch (plan.kind) {
    case core::MissionKind::scatter:
      return run_scatter_sim(*plan.scatter, o);
    case core::MissionKind::ropeway:
      return run_ropeway_sim(*plan.ropeway, o);
    case core::MissionKind::area:
      break;
  }
  return run_area_sim(*plan.area, o);
}
}  // namespace

void register_sim_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SimOptions>();
  CLI::App* sim =
      app.add_subcommand("sim", "Run a mission (area, scatter or ropeway) in one process (the reference)");
  sim->add_option("scenario", options->scenario,
                  "Scenario file (YAML; its kind says area, scatter or ropeway)")
      ->required()
      ->check(readable_file());
  sim->add_option("--out", options->out, "Run folder to write")->required();
  sim->add_flag("--every-step", options->every_step,
                "Execute every step instead of skipping idle stretches (same result, slower)");
  sim->add_flag("--memory-stores", options->memory_stores,
                "Keep bundle stores in memory instead of SQLite files");
  sim->add_flag("-q,--quiet", options->quiet, "No progress line");
  sim->callback([options, &exit_code] { exit_code = run_sim(*options); });
}

}  // namespace covernet::cli
