#pragma once
// The agent ids that more than one mission kind uses: the field gateway and
// the ground station (or station) that ends every relay chain.

#include <string>

namespace covernet::core {

inline const std::string kGatewayId = "gateway";
inline const std::string kGroundStationId = "ground_station";

}  // namespace covernet::core
