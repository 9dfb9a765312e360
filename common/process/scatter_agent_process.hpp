#pragma once
// The process body of a scatter mission's agents: a scatter drone
// (`covernet-uav`) or the ground station running the planner. Takes the same
// options as an area agent (--scenario, --id, --run-dir, --mode); the ground
// station appends each recorded drop to <run-dir>/scatter_run.csv as it
// happens, so a killed station leaves every drop up to its last step on disk.

namespace covernet::process {

// role: "uav" or "ground_station". Returns the exit code.
int run_scatter_agent(int argc, char** argv, const char* role);

}  // namespace covernet::process
