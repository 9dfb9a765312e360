#pragma once
// `covernet figure area --out DIR [--scenarios-dir D]`: runs the paper's nine
// area missions and writes Figs. 9–11 as SVG, the threshold table (CSV and
// Markdown) and one run folder per scenario; prints the check of the figures'
// expected shape (docs/reproduction.md).

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_figure_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
