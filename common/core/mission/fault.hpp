#pragma once
// A fault the launcher injects into a running mission (scenario key `faults:`):
// kill a process (SIGKILL) and start it again after a while, or freeze it
// (SIGSTOP/SIGCONT) for a while. In-process `covernet sim` has nothing to kill.

#include <cmath>
#include <string>
#include <vector>

#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

enum class FaultAction { kill, freeze };

struct Fault {
  FaultAction action = FaultAction::kill;
  std::string target;     // agent id
  double at = 0.0;        // sim seconds
  double duration = 0.0;  // kill: restart_after; freeze: duration (sim seconds); +inf: never restarted
  double end() const { return at + duration; }
  // A kill without restart: the process stays dead and the mission carries on
  // without it (ropeway cameras; the clock announces the loss).
  bool permanent() const { return action == FaultAction::kill && !std::isfinite(duration); }
};

const char* to_string(FaultAction action);

// Reads the optional `faults:` list of `root`. `agents` are the mission's
// agent ids; a target outside them, a time past `time_limit`, or two faults
// on one target whose windows [at, at + duration) overlap are ScenarioErrors.
// `permanent_targets`: agents a kill may omit `restart_after` for (killed for
// good); for any other agent `restart_after` is required.
std::vector<Fault> read_faults(YamlReader root, const std::vector<std::string>& agents, double time_limit,
                               const std::vector<std::string>& permanent_targets = {});

}  // namespace covernet::core
