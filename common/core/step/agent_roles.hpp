#pragma once
// Every agent role and the ids of the one-of-a-kind agents, in one place. A
// role names the process that runs the agent (`covernet-<role>`, see
// core/mission/agent_spec.hpp) and is what telemetry says its sender is.

#include <string>

namespace covernet::core {

inline const std::string kSnRole = "sn";            // sensing UAV
inline const std::string kGnRole = "gn";            // gateway UAV
inline const std::string kGatewayRole = "gateway";  // the field's exit to the ground station
inline const std::string kGroundStationRole = "ground_station";
inline const std::string kScatterDroneRole = "uav";  // scatter drone
inline const std::string kRopeCameraRole = "rope_camera";

// Ids of the agents a mission has exactly one of.
inline const std::string kGatewayId = kGatewayRole;
inline const std::string kGroundStationId = kGroundStationRole;

}  // namespace covernet::core
