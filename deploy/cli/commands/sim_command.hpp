#pragma once
// `covernet sim SCENARIO --out DIR`: the area mission in one process without
// DDS, the reference run. Writes summary.json, mscr.csv, mscr.svg and stores.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_sim_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
