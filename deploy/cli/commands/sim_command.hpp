#pragma once
// `covernet sim SCENARIO --out DIR`: a mission of any registered kind in one
// process without DDS, the reference run. Writes the kind's run folder
// (summary.json and the kind's results) and the stores.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_sim_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
