#pragma once
// One agent of a mission as the launcher sees it: its id and its role, which
// names the process that runs it (`covernet-<role>`).

#include <string>
#include <vector>

namespace covernet::core {

struct AgentSpec {
  std::string id;
  std::string role;  // one of core/step/agent_roles.hpp
};

inline std::vector<std::string> agent_ids(const std::vector<AgentSpec>& agents) {
  std::vector<std::string> ids;
  ids.reserve(agents.size());
  for (const AgentSpec& a : agents) ids.push_back(a.id);
  return ids;
}

}  // namespace covernet::core
