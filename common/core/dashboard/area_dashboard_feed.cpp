#include "core/dashboard/area_dashboard_feed.hpp"

#include <algorithm>
#include <cmath>

#include "core/dashboard/dashboard_json.hpp"

namespace covernet::core {

AreaDashboardFeed::AreaDashboardFeed(const AreaMission& mission, DashboardHub& hub)
    : mission_(mission), hub_(hub), grid_(mission.scenario().side, mission.scenario().depth) {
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
    if (a.role == "gateway") j["display"] = xyz_json({s.side * 1.08, s.side * 0.30, 0.0});
    if (a.role == "ground_station") j["display"] = xyz_json({s.side * 1.08, s.side * 0.08, 0.0});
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

void AreaDashboardFeed::on_telemetry(const std::string& agent, const Telemetry& telemetry, double t) {
  std::lock_guard lock(mutex_);
  auto it = motion_.find(agent);
  // The GN sends its segment to every SN: one event per change, not per copy.
  if (it != motion_.end() && it->second == telemetry) return;
  motion_[agent] = telemetry;
  latest_t_ = std::max(latest_t_, t);
  hub_.publish("telemetry", t,
               {{"agent", agent},
                {"role", telemetry.role},
                {"activity", telemetry.activity},
                {"segment", segment_json(telemetry.motion)}});
  update_links(t);
}

void AreaDashboardFeed::on_step_done(const std::string& agent, std::uint64_t step, const AgentCounters& counters) {
  std::lock_guard lock(mutex_);
  const double t = static_cast<double>(step) * mission_.scenario().dt;
  latest_t_ = std::max(latest_t_, t);
  auto it = counters_.find(agent);
  if (it == counters_.end() || !(it->second == counters)) {
    counters_[agent] = counters;
    hub_.publish("counters", t, {{"agent", agent}, {"counters", counters_json(counters)}});
  }
  update_links(t);
}

void AreaDashboardFeed::on_reports(const std::vector<LoggedReport>& reports) {
  std::lock_guard lock(mutex_);
  for (const LoggedReport& r : reports) {
    latest_t_ = std::max(latest_t_, r.arrived);
    const BlockIndex b = grid_.locate(r.report.position.x, r.report.position.y);
    if (!sensed_blocks_.insert(BlockGrid::linear(b)).second) continue;
    hub_.publish("block", r.arrived,
                 {{"col", b.col}, {"row", b.row}, {"sensed", r.report.sensed_at}, {"origin", r.id.origin}});
  }
}

void AreaDashboardFeed::on_mscr_rows(const std::vector<MscrRow>& rows) {
  std::lock_guard lock(mutex_);
  for (const MscrRow& row : rows) {
    latest_t_ = std::max(latest_t_, row.t);
    hub_.publish("mscr", row.t, {{"mscr", row.mscr}, {"r", row.ratios}, {"delivered", row.delivered}});
  }
}

void AreaDashboardFeed::publish_end() {
  std::lock_guard lock(mutex_);
  hub_.publish("end", latest_t_);
}

void AreaDashboardFeed::update_links(double t) {
  for (const Link& l : links_) {
    bool up = false;
    if (std::isfinite(l.spec.range)) {
      auto a = motion_.find(l.a);
      auto b = motion_.find(l.b);
      if (a == motion_.end() || b == motion_.end()) continue;  // not placed yet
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
