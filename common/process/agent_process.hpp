#pragma once
// The entry of an agent process main that serves more than one mission kind
// (the ground station): runs the area or the scatter agent body according to
// the `kind` of the scenario named by --scenario.

namespace covernet::process {

// Returns the exit code.
int run_agent_process(int argc, char** argv, const char* role);

}  // namespace covernet::process
