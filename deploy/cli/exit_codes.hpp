#pragma once
// Process exit codes shared by every `covernet` subcommand, so that scripts
// can tell bad input (fix the file or the command line) from a failed run.

namespace covernet::cli {

inline constexpr int kExitOk = 0;
// The command ran and failed: I/O error, internal error.
inline constexpr int kExitFailure = 1;
// Bad command line, or a scenario file that is missing or invalid.
inline constexpr int kExitBadInput = 2;

}  // namespace covernet::cli
