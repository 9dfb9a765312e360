#pragma once
// SIGTERM/SIGINT end an agent process's step loop instead of killing it, so
// its participant is deleted cleanly (which also removes its shared-memory
// files) and its outputs are flushed.

#include <atomic>

namespace covernet::process {

// Installs the handlers (idempotent); the flag turns true on a signal.
const std::atomic<bool>& install_stop_signal();

}  // namespace covernet::process
