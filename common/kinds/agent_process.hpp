#pragma once
// The body of every agent process main (`covernet-<role>`): reads the common
// options, picks the mission kind from the scenario's `kind`, runs that
// kind's agent body, and turns errors into exit codes (2: bad input, 1: a
// failure while running).

namespace covernet::process {

// role: one of core/step/agent_roles.hpp. Returns the exit code.
int run_agent_process(int argc, char** argv, const char* role);

}  // namespace covernet::process
