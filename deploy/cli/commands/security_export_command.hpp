#pragma once
// `covernet security export DIR OUT --id ID...` (or `--hosts FILE --scenario
// FILE`, one folder per host of a host plan): what each host needs of the key
// material, checked first, CA keys left behind (docs/security.md,
// "Provisioning keys per host").

#include <CLI/CLI.hpp>

namespace covernet::cli {

// Adds `export` to the `security` subcommand.
void register_security_export_command(CLI::App& security, int& exit_code);

}  // namespace covernet::cli
