#pragma once
// The one stop flag of a covernet process: SIGTERM/SIGINT (and whatever else
// the caller names) end its loop instead of killing it, so an agent deletes
// its participant cleanly (which also removes its shared-memory files) and
// flushes its outputs, and `covernet replay` stops its server.

#include <atomic>
#include <csignal>
#include <initializer_list>

namespace covernet::process {

// Installs the handler for `signals` (idempotent); the flag turns true on any of them.
const std::atomic<bool>& install_stop_signal(std::initializer_list<int> signals = {SIGTERM, SIGINT});

}  // namespace covernet::process
