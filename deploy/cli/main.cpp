// covernet: the front door. Each subcommand lives in its own file and
// registers itself with the app; its callback sets the process exit code.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "commands/coverage_command.hpp"
#include "commands/experiment_command.hpp"
#include "commands/figure_command.hpp"
#include "commands/plan_ropes_command.hpp"
#include "commands/plan_scatter_command.hpp"
#include "commands/replay_command.hpp"
#include "commands/run_command.hpp"
#include "commands/security_command.hpp"
#include "commands/sim_command.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace covernet::cli;
  CLI::App app{"covernet: distributed mobile-sensing coverage missions"};
  app.require_subcommand(1);

  int exit_code = kExitOk;
  register_coverage_command(app, exit_code);
  register_sim_command(app, exit_code);
  register_run_command(app, exit_code);
  register_figure_command(app, exit_code);
  register_experiment_command(app, exit_code);
  register_plan_scatter_command(app, exit_code);
  register_replay_command(app, exit_code);
  register_plan_ropes_command(app, exit_code);
  register_security_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is delivered as a ParseError with code 0; real usage errors are bad input.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "covernet: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return exit_code;
}
