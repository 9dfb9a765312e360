#include "launch_plan.hpp"

#include <filesystem>

#include "core/mission/area_mission.hpp"
#include "core/mission/ropeway_mission.hpp"
#include "core/mission/scatter_mission.hpp"

namespace covernet::cli {

LaunchPlan load_launch_plan(const std::string& path) {
  LaunchPlan plan;
  const std::string stem = std::filesystem::path(path).stem().string();
  plan.kind = core::read_mission_kind_file(path);
  if (plan.kind == core::MissionKind::scatter) {
    core::ScatterScenario s = core::load_scatter_scenario_file(path);
    if (s.name.empty()) s.name = stem;
    plan.name = s.name;
    plan.dt = s.dt;
    plan.limit_step = s.limit_step();
    plan.agents = core::ScatterMission(s).agents();
    plan.faults = s.faults;
    plan.scatter = std::move(s);
  } else if (plan.kind == core::MissionKind::ropeway) {
    core::RopewayScenario s = core::load_ropeway_scenario_file(path);
    if (s.name.empty()) s.name = stem;
    plan.name = s.name;
    plan.dt = s.dt;
    plan.limit_step = s.limit_step();
    plan.agents = core::RopewayMission(s).agents();
    plan.faults = s.faults;
    plan.ropeway = std::move(s);
  } else {
    core::AreaScenario s = core::load_area_scenario_file(path);
    if (s.name.empty()) s.name = stem;
    plan.name = s.name;
    plan.dt = s.dt;
    plan.limit_step = s.limit_step();
    plan.agents = core::AreaMission(s).agents();
    plan.faults = s.faults;
    plan.area = std::move(s);
  }
  return plan;
}

}  // namespace covernet::cli
