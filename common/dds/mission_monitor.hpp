#pragma once
// Watches a mission from the side for the dashboard: every agent's motion
// segments (the telemetry envelopes agents already send each other), the
// bundle transfers and custody acks between them, and every agent's step-done
// counters (what the clock already receives). It only
// reads; it publishes nothing and nobody waits for it, so lockstep results
// are unchanged. Runs its own thread; callbacks are called from it.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/step/agent.hpp"
#include "core/step/messages.hpp"

namespace covernet::dds {

class Participant;

struct MissionMonitorCallbacks {
  // sent_at: the sim time the agent sent it at.
  std::function<void(const std::string& agent, const core::Telemetry&, double sent_at)> telemetry;
  std::function<void(const std::string& agent, std::uint64_t step, const core::AgentCounters&)> step_done;
  // Bundle transfers and custody acks between agents (the links' measured figures).
  std::function<void(const core::Envelope&)> hop;
};

class MissionMonitor {
 public:
  // agents: whose envelope topics to watch (every agent of the mission).
  MissionMonitor(const Participant& participant, const std::vector<std::string>& agents,
                 MissionMonitorCallbacks callbacks);
  // Drains what has arrived, then stops the thread.
  ~MissionMonitor();
  MissionMonitor(const MissionMonitor&) = delete;
  MissionMonitor& operator=(const MissionMonitor&) = delete;

  std::uint64_t malformed() const { return malformed_.load(); }

 private:
  struct Endpoints;
  void run();
  // final: decide every held sample now (the last drain).
  bool poll(bool final);

  MissionMonitorCallbacks callbacks_;
  std::unique_ptr<Endpoints> io_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> malformed_{0};
  std::thread thread_;
};

}  // namespace covernet::dds
