// covernet-uav: one scatter drone (see process/agent_process.hpp).
#include "core/agents/agent_roles.hpp"
#include "process/agent_process.hpp"

int main(int argc, char** argv) {
  return covernet::process::run_agent_process(argc, argv, covernet::core::kScatterDroneRole.c_str());
}
