#pragma once
// A host plan (`covernet run --netns --hosts FILE`): which of a mission's
// processes runs on which host, so the same scenario runs on one machine or
// several. Loading checks it against the mission: every agent placed exactly
// once, no unknown agent, and every host within the one-host participant limit.

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mission/agent_spec.hpp"

namespace covernet::cli {

// A bad plan file; the text names the file, the host and what is wrong.
struct HostPlanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PlannedHost {
  std::string name;
  std::vector<std::string> agents;  // in the mission's order
};

struct HostPlan {
  std::vector<PlannedHost> hosts;              // in the file's order
  std::string clock_host;                      // where the launcher's clock runs
  std::map<std::string, std::string> host_of;  // agent id -> host name

  const std::string& host_of_agent(const std::string& agent) const { return host_of.at(agent); }
};

// DDS heartbeat period for a run with a host plan: with 10 ms, the clock's
// 262 tick writers and the replies to their heartbeats alone flooded its host's sockets.
inline constexpr std::uint32_t kHostPlanHeartbeatMs = 50;

// Parses the YAML text of a plan (`file` names it in errors) against the
// mission's agents. `discovery_server`: the run starts a Discovery Server in
// the ground station's host, one more participant there. Throws HostPlanError.
HostPlan parse_host_plan(const std::string& yaml_text, const std::string& file,
                         const std::vector<core::AgentSpec>& agents, bool discovery_server);

// Reads and parses FILE; throws HostPlanError (also when it cannot be read).
HostPlan load_host_plan(const std::string& file, const std::vector<core::AgentSpec>& agents,
                        bool discovery_server);

}  // namespace covernet::cli
