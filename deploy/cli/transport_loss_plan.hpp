#pragma once
// The unprivileged counterpart of --netns packet loss: the environment each
// agent process gets so that its DDS participant drops the links' packet_loss
// at the transport (common/dds/transport_loss.hpp). Participant ids are fixed
// (the clock 0, agents 1, 2, … in mission order) so peers' ports are known.

#include <map>
#include <string>
#include <vector>

#include "core/mission/area_mission.hpp"
#include "packet_loss_rules.hpp"

namespace covernet::cli {

inline constexpr std::uint32_t kClockParticipantId = 0;

// Agent id -> "NAME=VALUE" assignments; empty when no link has packet_loss
// (then participant ids stay automatic and shared memory stays on).
std::map<std::string, std::vector<std::string>> transport_loss_environment(
    const std::vector<core::AgentSpec>& agents, const std::vector<HostLink>& links);

}  // namespace covernet::cli
