#include "ropeway/ropeway_mission.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/relay/field_gateway.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core {

RopewayMission::RopewayMission(RopewayScenario scenario)
    : scenario_(std::move(scenario)), contacts_(scenario_.seed) {
  for (std::size_t e = 0; e < scenario_.camera_count(); ++e)
    agents_.push_back({rope_camera_id(e), kRopeCameraRole});
  agents_.push_back({kGatewayId, kGatewayRole});
  agents_.push_back({kGroundStationId, kGroundStationRole});
}

RopeCameraConfig RopewayMission::camera_config(std::size_t rope) const {
  const RopewayScenario& s = scenario_;
  const Rope& r = s.plan.ropes.at(rope);
  RopeCameraConfig c;
  c.id = rope_camera_id(rope);
  c.merged = {r.a, r.b};
  c.ends = {s.plan.merged_points[r.a].position, s.plan.merged_points[r.b].position};
  c.speed = s.speed;
  c.range = s.params.rd;
  if (s.schedule == RopeScheduleKind::dwell) {
    // The end whose merged point has the higher quota gets the full dwell,
    // the other end a share in proportion to its quota.
    const double qa = s.merged_quota(r.a);
    const double qb = s.merged_quota(r.b);
    const double top = std::max(qa, qb);
    c.dwell = top > 0.0 ? std::array<double, 2>{s.dwell * qa / top, s.dwell * qb / top}
                        : std::array<double, 2>{0.0, 0.0};
  }
  c.recovery_dwell = s.recovery_dwell;
  for (std::size_t e = 0; e < s.camera_count(); ++e) {
    c.ropes[rope_camera_id(e)] = {s.plan.ropes[e].a, s.plan.ropes[e].b};
  }
  c.gateway = kGatewayId;
  c.ground_station = kGroundStationId;
  c.link = s.camera_gateway;
  c.dt = s.dt;
  c.horizon = s.horizon;
  c.ack_timeout = s.ack_timeout();
  return c;
}

GatewayConfig RopewayMission::gateway_config() const {
  return field_gateway_config(scenario_.camera_gateway, scenario_.gateway_ground, scenario_.dt,
                              scenario_.ack_timeout());
}

RopewayStationConfig RopewayMission::station_config() const {
  RopewayStationConfig c;
  c.id = kGroundStationId;
  c.points = scenario_.points;
  c.quotas = scenario_.quotas;
  for (std::size_t e = 0; e < scenario_.camera_count(); ++e) c.cameras.insert(rope_camera_id(e));
  c.horizon = scenario_.horizon;
  c.gateway_link = scenario_.gateway_ground;
  c.ack_timeout = scenario_.ack_timeout();
  return c;
}

std::unique_ptr<Agent> RopewayMission::make_agent(const std::string& id, BundleStore& store) const {
  for (std::size_t e = 0; e < scenario_.camera_count(); ++e) {
    if (id == rope_camera_id(e)) return std::make_unique<RopeCameraAgent>(camera_config(e), store, contacts_);
  }
  if (id == kGatewayId) return std::make_unique<GatewayAgent>(gateway_config(), store, contacts_);
  if (id == kGroundStationId)
    return std::make_unique<RopewayStationAgent>(station_config(), store, contacts_);
  throw std::invalid_argument("no agent '" + id + "' in this mission");
}

}  // namespace covernet::core
