#include "commands/sim_command.hpp"

#include <iostream>
#include <memory>

#include "exit_codes.hpp"
#include "kinds/mission_kind_registry.hpp"
#include "launch/launch_plan.hpp"
#include "launch/readable_file_check.hpp"
#include "launch/sim_options.hpp"

namespace covernet::cli {

namespace {
int run_sim(const SimOptions& o) {
  const std::unique_ptr<const LaunchPlan> plan = load_launch_plan(o.scenario, "sim");
  if (!plan) return kExitBadInput;
  if (!plan->simulates_faults()) note_ignored_faults(plan->plan().faults.size());
  plan->simulate(prepare_simulation(o), o.out, o.quiet);
  return kExitOk;
}
}  // namespace

void register_sim_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SimOptions>();
  const std::string kinds = process::mission_kind_names();
  CLI::App* sim = app.add_subcommand("sim", "Run a mission (" + kinds + ") in one process (the reference)");
  sim->add_option("scenario", options->scenario, "Scenario file (YAML; its kind says " + kinds + ")")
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
