#pragma once
// The body every area-mission process main shares: read the options, build
// this process's agent from the scenario with its persistent store, and host
// it on the bus until the clock says stop. Each `covernet-<role>` main is one
// call to this with its role.

namespace covernet::process {

// role: "sn", "gn", "gateway" or "ground_station". Returns the exit code.
int run_area_agent(int argc, char** argv, const char* role);

}  // namespace covernet::process
