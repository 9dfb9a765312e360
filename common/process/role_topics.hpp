#pragma once
// The role table of DDS Security permissions: every process of a mission
// (each agent, the clock, the Discovery Server) and the topics it may publish
// and subscribe, read off the writers and readers the processes create. Each
// grant is what the code uses and nothing more; default is DENY.
// `covernet security init` writes them into each process's permissions document.

#include <string>
#include <vector>

#include "core/mission/agent_spec.hpp"

namespace covernet::process {

// Topic names, or fnmatch patterns such as "covernet/envelope/*".
struct RoleTopics {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// The launcher's participant: the lockstep clock and supervisor of `covernet run`.
inline const std::string kClockProcessId = "clock";
inline const std::string kClockProcessRole = "clock";
// fast-discovery-server, where the run uses one.
inline const std::string kDiscoveryServerProcessId = "discovery_server";
inline const std::string kDiscoveryServerProcessRole = "discovery_server";

// An agent's step traffic (lockstep_agent_host.cpp): its envelopes go to any
// recipient's topic, it reports each step and beacons its liveliness; it
// reads its own ticks and its own envelopes. The ground station also
// publishes the status topics and reads every agent's envelopes and step
// reports for the dashboard (mission_monitor.cpp).
RoleTopics agent_topics(const core::AgentSpec& agent);

// Ticks to every agent, AgentLost notices to any agent (lockstep_clock.cpp);
// it reads step reports and the agents' liveliness.
RoleTopics clock_topics();

// A Discovery Server only relays discovery: no topic of its own.
RoleTopics discovery_server_topics();

struct MissionProcess {
  std::string id;
  std::string role;
  RoleTopics topics;
};

// Every process of a mission: its agents in order, then the clock and the Discovery Server.
std::vector<MissionProcess> mission_processes(const std::vector<core::AgentSpec>& agents);

}  // namespace covernet::process
