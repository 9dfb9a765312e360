#include "scatter/scatter_dashboard_feed.hpp"

#include "core/dashboard/dashboard_json.hpp"

namespace covernet::core {

namespace {
nlohmann::json xy_json(const ScatterPoint& p) { return nlohmann::json::array({p.x(), p.y()}); }
nlohmann::json xy_json(const Vec3& p) { return nlohmann::json::array({p.x, p.y}); }
}  // namespace

ScatterDashboardFeed::ScatterDashboardFeed(const ScatterMission& mission, DashboardHub& hub)
    : MissionDashboardFeed(hub, mission.scenario().dt), mission_(mission) {}

void ScatterDashboardFeed::publish_mission() {
  const ScatterScenario& s = mission_.scenario();
  nlohmann::json candidates = nlohmann::json::array();
  for (const ScatterPoint& c : s.candidates()) candidates.push_back(xy_json(c));
  nlohmann::json agents = nlohmann::json::array();
  int drone = 0;
  for (const AgentSpec& a : mission_.agents()) {
    nlohmann::json j = {{"id", a.id}, {"role", a.role}};
    if (a.role == kScatterDroneRole) j["home"] = xy_json(s.homes.at(static_cast<std::size_t>(drone++)));
    agents.push_back(std::move(j));
  }
  hub_.publish("mission", 0.0,
               {{"mission",
                 {{"kind", "scatter"},
                  {"name", s.name},
                  {"method", to_string(s.method)},
                  {"sensors", s.sensors},
                  {"grid", s.grid},
                  {"spacing", s.spacing},
                  {"dt", s.dt},
                  {"candidates", candidates},
                  {"agents", agents}}}});
}

void ScatterDashboardFeed::on_drops(const std::vector<ScatterDrop>& drops) {
  std::lock_guard lock(mutex_);
  for (const ScatterDrop& d : drops) {
    if (!sensors_published_.insert(d.sensor).second) continue;
    note_time(d.t);
    hub_.publish("drop", d.t,
                 {{"sensor", d.sensor},
                  {"drone", d.drone},
                  {"target_index", d.target_index},
                  {"target", xy_json(d.target)},
                  {"landed", xy_json(d.landed)},
                  {"delta", d.delta},
                  {"cumulative_delta", d.cumulative_delta}});
  }
}

}  // namespace covernet::core
