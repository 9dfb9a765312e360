#include "launch/launch_plan.hpp"

#include <iostream>

#include "core/scenario/scenario_error.hpp"
#include "kinds/mission_kind_registry.hpp"

namespace covernet::cli {

std::unique_ptr<const LaunchPlan> load_launch_plan(const std::string& path, const std::string& command) {
  try {
    return process::load_mission(path);
  } catch (const core::ScenarioError& e) {
    std::cerr << "covernet " << command << ": " << e.located(path) << "\n";
    return nullptr;
  }
}

}  // namespace covernet::cli
