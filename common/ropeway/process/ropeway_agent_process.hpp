#pragma once
// The process body of a ropeway mission's agents: a rope camera
// (`covernet-rope-camera`), the gateway, or the ground station computing
// coverage. The station appends each coverage row to <run>/coverage.csv as
// it happens, publishes C_u and H1..H5 on covernet/coverage_status, and
// writes <run>/coverage.json when the clock stops the mission.

#include <atomic>

#include "process/agent_process_options.hpp"

namespace covernet::process {

void run_ropeway_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop);

}  // namespace covernet::process
