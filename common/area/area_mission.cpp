#include "area/area_mission.hpp"

#include <stdexcept>
#include <utility>

#include "area/gateway_uav_agent.hpp"
#include "area/ground_station_agent.hpp"
#include "area/sensing_plan.hpp"
#include "area/sensing_uav_agent.hpp"
#include "core/relay/field_gateway.hpp"
#include "core/relay/gateway_agent.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core {

AreaMission::AreaMission(AreaScenario scenario) : scenario_(std::move(scenario)), contacts_(scenario_.seed) {
  for (int i = 0; i < scenario_.sn_count(); ++i) agents_.push_back({sn_id(i), kSnRole});
  for (int g = 0; g < scenario_.gn_count; ++g) agents_.push_back({gn_id(g), kGnRole});
  agents_.push_back({kGatewayId, kGatewayRole});
  agents_.push_back({kGroundStationId, kGroundStationRole});
  for (int i = 0; i < scenario_.sn_count(); ++i)
    links_.push_back({"sn_gn", sn_id(i), gn_id(scenario_.gn_serving(i)), scenario_.sn_gn});
  for (int g = 0; g < scenario_.gn_count; ++g)
    links_.push_back({"gn_gateway", gn_id(g), kGatewayId, scenario_.gn_gateway});
  links_.push_back({"gateway_ground", kGatewayId, kGroundStationId, scenario_.gateway_ground});
  std::map<std::string, std::vector<Vec3>> plans;
  for (int i = 0; i < scenario_.sn_count(); ++i) plans.emplace(sn_id(i), sn_plan(i));
  plausibility_ = std::make_shared<const ReportPlausibility>(std::move(plans), scenario_.sensing_time,
                                                             scenario_.dt, kGroundStationId);
}

std::vector<Vec3> AreaMission::sn_plan(int i) const {
  const AreaScenario& s = scenario_;
  return sensing_points(s.policy, s.sub_area_origin(i), s.sub_area_side(), s.sub_area_blocks());
}

GroundStationConfig AreaMission::ground_station_config() const {
  GroundStationConfig c;
  c.id = kGroundStationId;
  c.side = scenario_.side;
  c.depth = scenario_.depth;
  c.level_weights = scenario_.level_weights;
  for (int i = 0; i < scenario_.sn_count(); ++i) c.sources.insert(sn_id(i));
  c.gateway_link = scenario_.gateway_ground;
  c.ack_timeout = scenario_.ack_timeout();
  c.gateway = kGatewayId;
  c.plausibility = plausibility_;
  return c;
}

namespace {

// GN g's route: in mobile mode its sub-area centres in SN order (the whole
// area's patrol with one GN), else one hover point.
std::vector<Vec3> gn_route(const AreaScenario& s, int g) {
  if (s.mode != ConnectionMode::mobile_intermittent) return {s.gn_part_centre(g)};
  const double half = s.sub_area_side() / 2.0;
  std::vector<Vec3> route;
  const SnRun run = s.sns_served_by(g);
  for (int i = run.first; i < run.end; ++i) route.push_back(s.sub_area_origin(i) + Vec3{half, half, 0.0});
  return route;
}

}  // namespace

std::unique_ptr<Agent> AreaMission::make_agent(const std::string& id, BundleStore& store) const {
  const AreaScenario& s = scenario_;
  for (int i = 0; i < s.sn_count(); ++i) {
    if (id != sn_id(i)) continue;
    SensingUavConfig c;
    c.id = id;
    c.plan = sn_plan(i);
    c.speed = s.sn_speed;
    c.sensing_time = s.sensing_time;
    c.mode = s.mode;
    c.batch = s.batch;
    c.gns = {gn_id(s.gn_serving(i))};
    c.link = s.sn_gn;
    c.dt = s.dt;
    c.destination = kGroundStationId;
    c.bundle_lifetime = s.bundle_lifetime;
    c.ack_timeout = s.ack_timeout();
    return std::make_unique<SensingUavAgent>(std::move(c), store, contacts_);
  }
  for (int g = 0; g < s.gn_count; ++g) {
    if (id != gn_id(g)) continue;
    GatewayUavConfig c;
    c.id = id;
    c.route = gn_route(s, g);  // from its first point at t = 0
    c.speed = s.gn_speed;
    const SnRun run = s.sns_served_by(g);
    for (int i = run.first; i < run.end; ++i) c.sns.push_back(sn_id(i));
    c.sn_link = s.sn_gn;
    c.gateway = kGatewayId;
    c.gateway_link = s.gn_gateway;
    c.dt = s.dt;
    c.ack_timeout = s.ack_timeout();
    c.plausibility = plausibility_;
    return std::make_unique<GatewayUavAgent>(std::move(c), store, contacts_);
  }
  if (id == kGatewayId) {
    GatewayConfig c = field_gateway_config(s.gn_gateway, s.gateway_ground, s.dt, s.ack_timeout());
    c.field.emplace();
    for (int g = 0; g < s.gn_count; ++g) c.field->insert(gn_id(g));
    c.bundle_check = [plausibility = plausibility_](const Envelope&, const Bundle& b, double now) {
      return plausibility->check(b, now);
    };
    return std::make_unique<GatewayAgent>(std::move(c), store, contacts_);
  }
  if (id == kGroundStationId) {
    return std::make_unique<GroundStationAgent>(ground_station_config(), store, contacts_);
  }
  throw std::invalid_argument("no agent '" + id + "' in this mission");
}

const LinkSpec* AreaMission::link_between(const std::string& a, const std::string& b) const {
  auto role_of = [&](const std::string& id) -> std::string {
    for (const AgentSpec& s : agents_) {
      if (s.id == id) return s.role;
    }
    return {};
  };
  const std::string ra = role_of(a);
  const std::string rb = role_of(b);
  auto is = [&](const std::string& x, const std::string& y) {
    return (ra == x && rb == y) || (ra == y && rb == x);
  };
  if (is(kSnRole, kGnRole)) return &scenario_.sn_gn;
  if (is(kGnRole, kGatewayRole)) return &scenario_.gn_gateway;
  if (is(kGatewayRole, kGroundStationRole)) return &scenario_.gateway_ground;
  return nullptr;
}

std::vector<std::string> AreaMission::peers_of(const std::string& id) const {
  std::vector<std::string> peers;
  for (const AreaLink& l : links_) {
    if (l.from == id) peers.push_back(l.to);
    if (l.to == id) peers.push_back(l.from);
  }
  return peers;
}

}  // namespace covernet::core
