#pragma once
// The one place covernet forks and execs a program (agent processes, system
// tools, experiment runs). Between fork and exec the child makes only
// async-signal-safe calls, since the launcher may already run DDS threads.
// No child outlives the process that started it, however that one ends.

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace covernet::cli {

struct ChildSetup {
  int stdin_fd = -1;               // becomes the child's stdin if >= 0
  int output_fd = -1;              // becomes its stdout and stderr if >= 0
  bool own_process_group = false;  // a terminal's Ctrl-C then reaches only the launcher
  char* const* envp = nullptr;     // nullptr: the launcher's environment
  // Sent to the child when the launcher ends, even by SIGKILL (PR_SET_PDEATHSIG).
  // SIGKILL by default: an agent's store is consistent at every step (a fault's
  // kill is no different), and a caught signal could leave it hanging in DDS.
  int death_signal = SIGKILL;
};

// Starts `argv[0]` (a path, no PATH lookup, no shell). Returns the child's
// pid, or -1 if fork failed (errno says why). If exec fails the child writes
// "exec PATH failed" to its output and exits with 127. The kernel ties the
// death signal to the calling *thread*: call this from one that lives as long
// as the launcher (covernet starts every child from its main thread). The
// signal survives exec, so a wrapper that execs (`ip netns exec`, `env`)
// passes it on to the program it runs; see launcher_death.hpp for wrappers that fork.
pid_t start_child(const std::vector<std::string>& argv, const ChildSetup& setup);

// Waits for `pid` to end (retrying on EINTR) and returns its wait status.
int wait_for_child(pid_t pid);

// A wait status as a shell would report it: the exit code, or 128 + signal.
int exit_code_of(int status);

}  // namespace covernet::cli
