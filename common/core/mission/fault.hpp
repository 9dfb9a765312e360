#pragma once
// A fault the launcher injects into a running mission (scenario key `faults:`):
// kill a process (SIGKILL) and start it again after a while, or freeze it
// (SIGSTOP/SIGCONT) for a while. In-process `covernet sim` has nothing to kill.

#include <string>
#include <vector>

#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

enum class FaultAction { kill, freeze };

struct Fault {
  FaultAction action = FaultAction::kill;
  std::string target;     // agent id
  double at = 0.0;        // sim seconds
  double duration = 0.0;  // kill: restart_after; freeze: duration (sim seconds)
  double end() const { return at + duration; }
};

const char* to_string(FaultAction action);

// Reads the optional `faults:` list of `root`. `agents` are the mission's
// agent ids; a target outside them, a time past `time_limit`, or two faults
// on one target whose windows [at, at + duration) overlap are ScenarioErrors.
std::vector<Fault> read_faults(YamlReader root, const std::vector<std::string>& agents,
                               double time_limit);

}  // namespace covernet::core
