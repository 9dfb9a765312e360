#include "area/area_dashboard_feed.hpp"

#include <algorithm>
#include <cmath>

#include "core/step/agent_roles.hpp"
#include "core/dashboard/dashboard_json.hpp"

namespace covernet::core {

AreaDashboardFeed::AreaDashboardFeed(const AreaMission& mission, DashboardHub& hub)
    : MissionDashboardFeed(hub, mission.scenario().dt), mission_(mission), grid_(mission.scenario().side, mission.scenario().depth) {
  const AreaScenario& s = mission.scenario();
  for (int i = 0; i < s.sn_count(); ++i) links_.push_back({sn_id(i), kGnId, s.sn_gn});
  links_.push_back({kGnId, kGatewayId, s.gn_gateway});
  links_.push_back({kGatewayId, kGroundStationId, s.gateway_ground});
}

void AreaDashboardFeed::publish_mission() {
  const AreaScenario& s = mission_.scenario();
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentSpec& a : mission_.agents()) {
    nlohmann::json j = {{"id", a.id}, {"role", a.role}};
    // The gateway and the ground station have no place in the scenario (their
    // links have no range); the page draws them beside the area.
    if (a.role == kGatewayRole) j["display"] = xyz_json({s.side * 1.08, s.side * 0.30, 0.0});
    if (a.role == kGroundStationRole) j["display"] = xyz_json({s.side * 1.08, s.side * 0.08, 0.0});
    agents.push_back(std::move(j));
  }
  nlohmann::json links = nlohmann::json::array();
  for (const Link& l : links_) links.push_back({{"a", l.a}, {"b", l.b}, {"range", finite_or_null(l.spec.range)}});
  nlohmann::json weights = s.level_weights;
  hub_.publish("mission", 0.0,
               {{"mission",
                 {{"kind", "area"},
                  {"name", s.name},
                  {"side", s.side},
                  {"depth", s.depth},
                  {"dt", s.dt},
                  {"level_weights", weights},
                  {"agents", agents},
                  {"links", links}}}});
}

void AreaDashboardFeed::on_reports(const std::vector<LoggedReport>& reports) {
  std::lock_guard lock(mutex_);
  for (const LoggedReport& r : reports) {
    note_time(r.arrived);
    const BlockIndex b = grid_.locate(r.report.position.x, r.report.position.y);
    if (!sensed_blocks_.insert(BlockGrid::linear(b)).second) continue;
    hub_.publish("block", r.arrived,
                 {{"col", b.col}, {"row", b.row}, {"sensed", r.report.sensed_at}, {"origin", r.id.origin}});
  }
}

void AreaDashboardFeed::on_mscr_rows(const std::vector<MscrRow>& rows) {
  std::lock_guard lock(mutex_);
  for (const MscrRow& row : rows) {
    note_time(row.t);
    hub_.publish("mscr", row.t, {{"mscr", row.mscr}, {"r", row.ratios}, {"delivered", row.delivered}});
  }
}

void AreaDashboardFeed::after_agent_report(double t) {
  for (const Link& l : links_) {
    bool up = false;
    if (std::isfinite(l.spec.range)) {
      auto a = motion().find(l.a);
      auto b = motion().find(l.b);
      if (a == motion().end() || b == motion().end()) continue;  // not placed yet
      up = ContactModel::up(l.spec, t, a->second.motion.position_at(t), b->second.motion.position_at(t));
    } else {
      up = !ContactModel::in_outage(l.spec, t);
    }
    const std::string key = l.a + "|" + l.b;
    auto it = link_up_.find(key);
    if (it != link_up_.end() && it->second == up) continue;
    link_up_[key] = up;
    hub_.publish("link", t, {{"a", l.a}, {"b", l.b}, {"up", up}});
  }
}

}  // namespace covernet::core
