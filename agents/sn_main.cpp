// covernet-sn: one sensing UAV of an area mission (see kinds/agent_process.hpp).
#include "core/step/agent_roles.hpp"
#include "kinds/agent_process.hpp"

int main(int argc, char** argv) {
  return covernet::process::run_agent_process(argc, argv, covernet::core::kSnRole.c_str());
}
