// covernet-ground-station: one ground_station agent process (see process/area_agent_process.hpp).
#include "process/area_agent_process.hpp"

int main(int argc, char** argv) { return covernet::process::run_area_agent(argc, argv, "ground_station"); }
