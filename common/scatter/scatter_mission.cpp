#include "scatter/scatter_mission.hpp"

#include <stdexcept>
#include <utility>

#include "core/step/agent_roles.hpp"

namespace covernet::core {

ScatterMission::ScatterMission(ScatterScenario scenario) : scenario_(std::move(scenario)) {
  for (int i = 0; i < scenario_.drone_count(); ++i)
    agents_.push_back({scatter_drone_id(i), kScatterDroneRole});
  agents_.push_back({kGroundStationId, kGroundStationRole});
}

ScatterDroneConfig ScatterMission::drone_config(int drone) const {
  ScatterDroneConfig c;
  c.id = scatter_drone_id(drone);
  c.ground_station = kGroundStationId;
  c.landing = scenario_.landing_model(drone);
  c.speed = scenario_.speed;
  c.dt = scenario_.dt;
  c.seed = scenario_.seed;
  return c;
}

ScatterPlannerConfig ScatterMission::planner_config() const {
  ScatterPlannerConfig c;
  c.id = kGroundStationId;
  for (int i = 0; i < scenario_.drone_count(); ++i) {
    c.drones.push_back(scatter_drone_id(i));
    c.landing.push_back(scenario_.landing_model(i));
  }
  c.candidates = scenario_.candidates();
  c.kernel = scenario_.kernel;
  c.method = scenario_.method;
  c.sensors = scenario_.sensors;
  c.quadrature_order = scenario_.quadrature_order;
  c.lattice_points = scenario_.lattice_points;
  c.smi_locality = scenario_.smi_locality;
  c.seed = scenario_.seed;
  return c;
}

std::unique_ptr<Agent> ScatterMission::make_agent(const std::string& id, BundleStore& store) const {
  for (int i = 0; i < scenario_.drone_count(); ++i) {
    if (id == scatter_drone_id(i)) return std::make_unique<ScatterDroneAgent>(drone_config(i), store);
  }
  if (id == kGroundStationId) return std::make_unique<ScatterPlannerAgent>(planner_config(), store);
  throw std::invalid_argument("no agent '" + id + "' in this mission");
}

}  // namespace covernet::core
