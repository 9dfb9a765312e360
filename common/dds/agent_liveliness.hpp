#pragma once
// Which agent processes are alive, by DDS liveliness (not a timer of ours):
// every agent process keeps an AgentAliveBeacon, a writer on
// covernet/agent_alive whose liveliness is MANUAL_BY_TOPIC with a lease of
// kAgentLeaseMs, asserted by a thread of its own every kAgentAssertMs while
// the process runs; the clock's
// LivelinessMonitor maps each such writer to its agent from the one sample
// it wrote, and reports the agent lost when Fast DDS reports that writer's
// liveliness lost (on_liveliness_changed) — a SIGKILLed process within about
// one lease.

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace covernet::dds {

class Participant;

// Eight assertions per lease: with 67 processes starting on two cores a
// 1 s lease with four was lost now and then for processes that were alive.
inline constexpr int kAgentLeaseMs = 2000;
inline constexpr int kAgentAssertMs = 250;

class AgentAliveBeacon {
 public:
  AgentAliveBeacon(const Participant& participant, const std::string& agent);
  ~AgentAliveBeacon();
  AgentAliveBeacon(const AgentAliveBeacon&) = delete;
  AgentAliveBeacon& operator=(const AgentAliveBeacon&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class LivelinessMonitor {
 public:
  explicit LivelinessMonitor(const Participant& participant);
  ~LivelinessMonitor();
  LivelinessMonitor(const LivelinessMonitor&) = delete;
  LivelinessMonitor& operator=(const LivelinessMonitor&) = delete;

  // Agents whose beacon's liveliness was lost since the monitor started.
  std::set<std::string> lost() const;
  // Blocks until `agent`'s liveliness is lost or `timeout` passes; true if lost.
  bool wait_lost(const std::string& agent, std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::dds
