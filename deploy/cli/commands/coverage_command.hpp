#pragma once
// `covernet coverage FILE.yaml [--json]`: exact coverage ratios C_u of a
// camera scenario and the evaluation functions H1–H5 (docs/model.md#camera-coverage).

#include <CLI/CLI.hpp>

namespace covernet::cli {

// Adds the subcommand to `app`; when it runs, its exit code is stored in
// `exit_code` (which must outlive app.parse()).
void register_coverage_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
