#pragma once
// `covernet security init DIR --scenario FILE`: the key material of DDS
// Security for every process of a scenario (docs/security.md, "Key material").
// `covernet security check DIR [--scenario FILE]`: checks each process's
// files as Fast DDS would take them, one line per process (exit 2 on any fault).

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_security_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
