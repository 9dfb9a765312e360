#pragma once
// The one list of mission kinds: every kind a scenario's `kind` may name,
// with what `covernet sim`, `covernet run` and the agent processes need of it
// (process/mission_kind_support.hpp). A new kind is one line here.

#include <memory>
#include <string>
#include <vector>

#include "process/mission_kind_support.hpp"

namespace covernet::process {

// Every registered kind; the first is the default of a scenario without `kind`.
const std::vector<const MissionKindSupport*>& mission_kinds();

// The kinds' names for a help text: "area, scatter or ropeway".
std::string mission_kind_names();

// The kind a scenario file names. Throws core::ScenarioError if the file
// cannot be read, is not YAML or names no registered kind.
const MissionKindSupport& mission_kind_of_file(const std::string& path);

// The scenario file loaded by its kind. Throws core::ScenarioError for a bad file.
std::unique_ptr<const LoadedMission> load_mission(const std::string& path);

}  // namespace covernet::process
