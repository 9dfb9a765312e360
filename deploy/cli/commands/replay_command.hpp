#pragma once
// `covernet replay RUN_DIR [--http ADDR:PORT]`: serves the dashboard page for
// a recorded run (<run>/dashboard/events.jsonl) with a time slider and
// play/pause, until interrupted.

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_replay_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
