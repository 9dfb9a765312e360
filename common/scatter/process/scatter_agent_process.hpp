#pragma once
// The scatter mission's agent body: a scatter drone (`covernet-uav`) or the
// ground station running the planner. The ground station appends each
// recorded drop to <run>/scatter_run.csv as it happens, so a killed station
// leaves every drop up to its last step on disk.

#include <atomic>

#include "process/agent_process_options.hpp"

namespace covernet::process {

// Throws ScenarioError, WrongAgentError or std::exception (see agent_process.hpp).
void run_scatter_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop);

}  // namespace covernet::process
