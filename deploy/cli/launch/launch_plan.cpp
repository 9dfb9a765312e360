#include "launch/launch_plan.hpp"

#include <filesystem>
#include <utility>

#include "area/area_mission.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "scatter/scatter_mission.hpp"

namespace covernet::cli {

namespace {
// What every kind shares, taken from its scenario, which the plan then keeps
// in `slot`. A scenario without a name is named after its file.
template <class Mission, class Scenario>
void plan_mission(LaunchPlan& plan, Scenario scenario, const std::string& path,
                  std::optional<Scenario>& slot) {
  if (scenario.name.empty()) scenario.name = std::filesystem::path(path).stem().string();
  plan.name = scenario.name;
  plan.dt = scenario.dt;
  plan.limit_step = scenario.limit_step();
  plan.agents = Mission(scenario).agents();
  plan.faults = scenario.faults;
  slot = std::move(scenario);
}
}  // namespace

LaunchPlan load_launch_plan(const std::string& path) {
  LaunchPlan plan;
  plan.kind = core::read_mission_kind_file(path);
  switch (plan.kind) {
    case core::MissionKind::scatter:
      plan_mission<core::ScatterMission>(plan, core::load_scatter_scenario_file(path), path, plan.scatter);
      break;
    case core::MissionKind::ropeway:
      plan_mission<core::RopewayMission>(plan, core::load_ropeway_scenario_file(path), path, plan.ropeway);
      break;
    case core::MissionKind::area:
      plan_mission<core::AreaMission>(plan, core::load_area_scenario_file(path), path, plan.area);
      break;
  }
  return plan;
}

}  // namespace covernet::cli
