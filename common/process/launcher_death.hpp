#pragma once
// An agent started by `covernet run` never outlives it. The launcher arms
// each child's death signal between fork and exec (cli::start_child), which
// covers the agent whenever the programs between launcher and agent exec
// (`ip netns exec`, `env`). The agent arms it once more itself, as a second
// line, because the kernel's signal belongs to the parent *process* and is
// lost in two cases the launcher cannot see: a wrapper that forks (`nsenter
// --fork`, `ip -all netns exec`, `sudo`) makes the agent a grandchild, and
// exec of a set-user-ID or file-capability program clears the signal. Armed
// by the agent, it follows its real parent; a forking wrapper got the
// launcher's signal itself, so the chain still ends at the launcher.

namespace covernet::process {

// Set by `covernet run` for every process it starts: the launcher's pid.
// Agents started another way (systemd units, by hand) do not have it and are
// left alone: they must outlive the shell that started them.
inline constexpr const char* kLauncherPidEnv = "COVERNET_LAUNCHER_PID";

// With $COVERNET_LAUNCHER_PID set, asks for SIGKILL when this process's
// parent ends, and returns false if the launcher has already ended (the
// process must exit now: the signal armed too late will never come). Returns
// true otherwise. Throws std::invalid_argument if the variable is not a pid.
bool die_with_launcher();

}  // namespace covernet::process
