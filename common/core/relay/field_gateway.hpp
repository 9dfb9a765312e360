#pragma once
// The gateway that both the area and the ropeway mission put between their
// field (the GN, or the rope cameras) and the ground station.

#include <cstdint>

#include "core/dtn/contact_model.hpp"
#include "core/relay/gateway_agent.hpp"

namespace covernet::core {

// field_link: field -> gateway; ground_link: gateway -> ground station.
GatewayConfig field_gateway_config(const LinkSpec& field_link, const LinkSpec& ground_link, double dt,
                                   AckTimeout ack_timeout);

}  // namespace covernet::core
