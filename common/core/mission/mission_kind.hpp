#pragma once
// Which mission a scenario file describes (its `kind` key: area, the default,
// scatter or ropeway), so that `covernet sim`, `covernet run` and the agent processes
// can hand it to the right mission type.

#include <string>

namespace covernet::core {

enum class MissionKind { area, scatter, ropeway };

// Reads only `kind`; the mission's own loader validates the rest. Throws
// ScenarioError if the file cannot be read, is not YAML or names another kind.
MissionKind read_mission_kind_file(const std::string& path);

}  // namespace covernet::core
