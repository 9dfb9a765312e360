// covernet-ground-station: the ground station of any mission kind (see process/agent_process.hpp).
#include "core/agents/agent_roles.hpp"
#include "process/agent_process.hpp"

int main(int argc, char** argv) {
  return covernet::process::run_agent_process(argc, argv, covernet::core::kGroundStationRole.c_str());
}
