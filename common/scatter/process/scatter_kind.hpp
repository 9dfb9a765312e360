#pragma once
// The scatter mission kind as the front door and the agent processes use it
// (process/mission_kind_support.hpp); registered in kinds/.

#include "process/mission_kind_support.hpp"

namespace covernet::process {

const MissionKindSupport& scatter_kind();

}  // namespace covernet::process
