#pragma once
// `covernet experiment SCENARIO --sweep KEY=V1,V2 [--sweep ...] --repeat N --out DIR`:
// runs every setting of the sweep grid N times (with `covernet run`, or
// `covernet sim` for speed), each into DIR/<setting>/<repeat>/, and writes
// experiment.csv, experiment.md and experiment.svg comparing the settings.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_experiment_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
