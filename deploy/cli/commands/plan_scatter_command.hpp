#pragma once
// `covernet plan-scatter --alpha AX,AY --sensors N --trials T --seed S --out DIR`:
// seed 002's Fig. 5 experiment. Runs the SMI planner, Krause's MI greedy and
// random targets on common random landings, writes scatter.csv and
// scatter.svg to DIR and prints the table.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_plan_scatter_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
