#pragma once
// `covernet run SCENARIO --out DIR`: the area mission as one OS process per
// agent on the DDS bus, with the clock in the launcher. Shows progress, stops
// every child when the mission ends or one dies, and writes the run folder.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_run_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
