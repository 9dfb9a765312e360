// covernet-gateway: the gateway that relays field data to the ground station (see kinds/agent_process.hpp).
#include "core/step/agent_roles.hpp"
#include "kinds/agent_process.hpp"

int main(int argc, char** argv) {
  return covernet::process::run_agent_process(argc, argv, covernet::core::kGatewayRole.c_str());
}
