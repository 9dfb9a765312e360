#include "commands/sim_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include "core/mission/run_folder.hpp"
#include "exit_codes.hpp"
#include "kinds/mission_kind_registry.hpp"
#include "launch/launch_plan.hpp"
#include "launch/progress_line.hpp"
#include "launch/readable_file_check.hpp"
#include "launch/sim_options.hpp"

namespace covernet::cli {

namespace {
int run_sim(const SimOptions& o) {
  const std::unique_ptr<const LaunchPlan> plan = load_launch_plan(o.scenario, "sim");
  if (!plan) return kExitBadInput;
  if (o.event_log && !plan->simulates_event_log()) {
    std::cerr << "covernet sim: --event-log: only area missions record the dashboard's event log in sim; "
                 "run this one with `covernet run` to see it on the dashboard\n";
    return kExitBadInput;
  }
  try {
    core::prepare_run_folder(o.out, o.force);
  } catch (const core::RunFolderError& e) {
    std::cerr << "covernet sim: --out " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!plan->simulates_faults()) note_ignored_faults(plan->plan().faults.size());
  core::SimulationOptions options = prepare_simulation(o);
  ProgressLine line(*plan, std::chrono::steady_clock::now());
  if (!o.quiet) {
    options.progress = [&line](const core::RunProgress& p) {
      if (!line.due()) return;
      std::uint64_t generated = 0;
      std::uint64_t delivered = 0;
      for (const auto& [id, c] : *p.counters) {
        generated += c.generated;
        delivered += c.delivered;
      }
      line.print(p.time, p.mscr, delivered, generated, p.steps_executed);
    };
  }
  plan->simulate(options, o.out, o.quiet);
  line.finish();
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
  sim->add_flag("--event-log", options->event_log,
                "Record the dashboard's event log (<out>/dashboard/events.jsonl) for `covernet replay` "
                "(area missions)");
  sim->add_flag("--force", options->force,
                "Replace --out if it is an earlier run folder (else an existing one is refused)");
  sim->callback([options, &exit_code] { exit_code = run_sim(*options); });
}

}  // namespace covernet::cli
