#pragma once
// One agent of a mission as the launcher sees it: its id and its role, which
// names the process that runs it (`covernet-<role>`).

#include <string>

namespace covernet::core {

struct AgentSpec {
  std::string id;
  std::string role;  // one of core/step/agent_roles.hpp
};

}  // namespace covernet::core
