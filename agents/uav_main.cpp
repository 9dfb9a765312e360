// covernet-uav: one scatter drone process (see process/scatter_agent_process.hpp).
#include "process/scatter_agent_process.hpp"

int main(int argc, char** argv) { return covernet::process::run_scatter_agent(argc, argv, "uav"); }
