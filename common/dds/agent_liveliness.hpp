#pragma once
// Which agent processes are alive, by DDS liveliness (not a timer of ours):
// every agent process keeps an AgentAliveBeacon, a writer on
// covernet/agent_alive whose liveliness is MANUAL_BY_TOPIC with a lease of
// kAgentLeaseMs, asserted by a thread of its own every kAgentAssertMs while
// the process runs; the clock's
// LivelinessMonitor maps each such writer to its agent from the one sample
// it wrote, and reports the agent lost when Fast DDS reports that writer's
// liveliness lost (on_liveliness_changed) — a SIGKILLed process within about
// one lease. The clock watches an agent only from its ready report until it
// tells the agents to stop: during start-up a reader may match a beacon (and
// start its lease) well before the beacon's writer matches the reader and its
// assertions arrive, which Fast DDS reports as a loss although the process is
// alive, and at the stop every beacon ends with its process. A lapse counts
// as a loss only once it has lasted kAgentLossGraceMs, and only if Fast DDS
// still counts a beacon not alive then (its reports of several beacons at
// once can name the wrong one; docs/architecture.md).

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace covernet::dds {

class Participant;

// A 2 s lease (asserted every 250 ms) was never reported lost for a killed
// beacon in a clean-clone CI run (test_agent_liveliness; possibly a beacon
// killed before the monitor saw it alive, which Fast DDS never reports lost:
// the test now waits for wait_alive), so 1 s it stays. With 67 processes
// starting on two cores a live process's beacon was reported lost before its
// assertions arrived: the clock counts losses only between ready and stop.
inline constexpr int kAgentLeaseMs = 1000;
inline constexpr int kAgentAssertMs = 250;
// A watched beacon counts as lost once Fast DDS has reported it not alive for
// this long without it asserting again: with 67 processes and other builds on
// two cores, live beacons lapsed for 10-400 ms many times a run and, with a
// 1 s grace, now and then for longer. A kill is confirmed this much later.
inline constexpr int kAgentLossGraceMs = 3000;

class AgentAliveBeacon {
 public:
  AgentAliveBeacon(const Participant& participant, const std::string& agent);
  ~AgentAliveBeacon();
  AgentAliveBeacon(const AgentAliveBeacon&) = delete;
  AgentAliveBeacon& operator=(const AgentAliveBeacon&) = delete;

  // Readers (the clock's monitor) the beacon's writer is matched with.
  std::size_t matched_count() const;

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

  // From now on a loss of `agent`'s liveliness counts (and one that happened
  // before, if its beacon is still not alive, counts now).
  void watch(const std::string& agent);
  // Agents told to stop end their beacons: those losses are expected.
  void stop_watching();
  // Watched agents whose beacon's liveliness was lost (and not regained).
  std::set<std::string> lost() const;
  // Blocks until Fast DDS reports `agent`'s beacon alive (its assertions
  // reach us: only then can its loss be reported) or `timeout` passes.
  bool wait_alive(const std::string& agent, std::chrono::milliseconds timeout) const;
  // Blocks until `agent`'s liveliness is lost or `timeout` passes; true if lost.
  bool wait_lost(const std::string& agent, std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::dds
