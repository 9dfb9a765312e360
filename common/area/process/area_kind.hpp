#pragma once
// The area mission kind as the front door and the agent processes use it
// (process/mission_kind_support.hpp); registered in kinds/.

#include "process/mission_kind_support.hpp"

namespace covernet::process {

const MissionKindSupport& area_kind();

}  // namespace covernet::process
