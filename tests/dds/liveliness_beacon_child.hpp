#pragma once
// The child side of the liveliness test: `covernet_dds_tests --beacon ID`
// joins the domain, keeps an AgentAliveBeacon for ID, prints "ready" and
// waits to be killed. main() dispatches here before gtest starts.

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "dds/agent_liveliness.hpp"
#include "dds/participant.hpp"

namespace covernet::dds::test {

inline constexpr const char* kBeaconFlag = "--beacon";

[[noreturn]] inline void run_beacon_child(const std::string& agent) {
  Participant participant({.name = participant_name_for(agent)});
  AgentAliveBeacon beacon(participant, agent);
  std::printf("ready\n");
  std::fflush(stdout);
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace covernet::dds::test
