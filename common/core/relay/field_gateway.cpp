#include "core/relay/field_gateway.hpp"

#include "core/step/agent_roles.hpp"  // kGatewayId, kGroundStationId

namespace covernet::core {

GatewayConfig field_gateway_config(const LinkSpec& field_link, const LinkSpec& ground_link, double dt,
                                   AckTimeout ack_timeout) {
  GatewayConfig c;
  c.id = kGatewayId;
  c.gn_link = field_link;
  c.ground_station = kGroundStationId;
  c.ground_link = ground_link;
  c.dt = dt;
  c.ack_timeout = ack_timeout;
  return c;
}

}  // namespace covernet::core
