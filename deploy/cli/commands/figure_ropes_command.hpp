#pragma once
// `covernet figure ropes --out DIR`: seed 001's Tables 2-3 (both methods,
// q = 1, 0.75, 0.5, 0.25, both maps) as Markdown and CSV with the paper's
// figures alongside, a plan-view SVG and plan JSON per plan, and the maps.

#include <CLI/CLI.hpp>

namespace covernet::cli {

// Adds `ropes` under the `figure` subcommand.
void register_figure_ropes_command(CLI::App& figure, int& exit_code);

}  // namespace covernet::cli
