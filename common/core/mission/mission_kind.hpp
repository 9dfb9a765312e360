#pragma once
// Which mission a scenario file describes (its `kind` key), so that `covernet
// sim`, `covernet run` and the agent processes can hand it to the right kind.
// The kinds themselves are registered above the kinds' folders (kinds/).

#include <string>
#include <vector>

namespace covernet::core {

// Reads only `kind`, one of `kinds` (missing: the first of them); the kind's
// own loader validates the rest. Throws ScenarioError if the file cannot be
// read, is not YAML or names another kind.
std::string read_mission_kind_file(const std::string& path, const std::vector<std::string>& kinds);

}  // namespace covernet::core
