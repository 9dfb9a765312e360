#include "area/area_dashboard_feed.hpp"

#include <algorithm>
#include <cmath>

#include "core/dashboard/dashboard_json.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core {

namespace {

std::vector<AreaDashboardFeed::Link> mission_links(const AreaMission& mission) {
  std::vector<AreaDashboardFeed::Link> links;
  for (const AreaLink& l : mission.links()) links.push_back({l.from, l.to, l.spec, l.kind});
  return links;
}

// Bundles flow from a link's first end to its second.
std::vector<LinkQuality> unmeasured(const std::vector<AreaDashboardFeed::Link>& links) {
  std::vector<LinkQuality> out;
  for (const auto& l : links) {
    LinkQuality q;
    q.link = l.key;
    q.a = l.a;
    q.b = l.b;
    out.push_back(q);
  }
  return out;
}

}  // namespace

AreaDashboardFeed::AreaDashboardFeed(const AreaMission& mission, DashboardHub& hub)
    : MissionDashboardFeed(hub, mission.scenario().dt),
      mission_(mission),
      grid_(mission.scenario().side, mission.scenario().depth),
      links_(mission_links(mission)),
      quality_(unmeasured(links_)) {}

void AreaDashboardFeed::on_link_packets(const std::vector<LinkPackets>& packets) {
  std::lock_guard lock(mutex_);
  quality_.on_packets(packets);
}

std::vector<LinkQuality> AreaDashboardFeed::link_quality() {
  std::lock_guard lock(mutex_);
  return quality_.links();
}

void AreaDashboardFeed::after_counters(const std::string& agent, const AgentCounters& counters) {
  quality_.on_counters(agent, counters);
}

void AreaDashboardFeed::after_hop(const Envelope& e) {
  if (const auto* transfer = std::get_if<BundleTransfer>(&e.payload))
    quality_.on_transfer(e.from, e.to, transfer->bundle);
  if (const auto* ack = std::get_if<CustodyAck>(&e.payload))
    quality_.on_ack(e.from, e.to, ack->ids, e.sent_at);
}

void AreaDashboardFeed::before_end(double t) { publish_link_quality(t); }

void AreaDashboardFeed::publish_link_quality(double t) {
  quality_published_at_ = t;
  for (std::size_t i : quality_.take_changed()) hub_.publish("link_quality", t, to_json(quality_.links()[i]));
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
  for (const Link& l : links_)
    links.push_back({{"a", l.a}, {"b", l.b}, {"range", finite_or_null(l.spec.range)}});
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
  if (t >= quality_published_at_ + kLinkQualityInterval) publish_link_quality(t);
}

}  // namespace covernet::core
