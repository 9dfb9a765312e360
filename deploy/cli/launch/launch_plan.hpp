#pragma once
// The scenario file of `covernet sim` and `covernet run`, loaded by its mission
// kind (kinds/mission_kind_registry.hpp): the plan the launcher starts and
// clocks, and the kind's own sim and run results. Both commands load and name
// it alike.

#include <memory>
#include <string>

#include "process/mission_kind_support.hpp"

namespace covernet::cli {

using LaunchPlan = process::LoadedMission;

// Null after saying on stderr what is wrong with the file
// ("covernet <command>: <file>:<line>: ...").
std::unique_ptr<const LaunchPlan> load_launch_plan(const std::string& path, const std::string& command);

}  // namespace covernet::cli
