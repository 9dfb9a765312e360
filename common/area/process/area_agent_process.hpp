#pragma once
// The area mission's agent body: builds this process's agent (SN, GN,
// gateway or ground station) from the scenario with its persistent store and
// hosts it on the bus. The ground station also appends its MSCR rows to
// <run>/mscr.csv as they happen and feeds the dashboard.

#include <atomic>

#include "process/agent_process_options.hpp"

namespace covernet::process {

// Throws ScenarioError, WrongAgentError or std::exception (see agent_process.hpp).
void run_area_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop);

}  // namespace covernet::process
