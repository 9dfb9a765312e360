#pragma once
// What every mission kind's dashboard feed shares: each agent's motion
// segments and step-done counters, published only when they change (the same
// segment reaches the ground station once per recipient, counters arrive
// every step), the latest sim time any input carried, and the "end" event.
// Thread-safe: the station's step loop and the monitor thread both feed it;
// a mission's feed adds its own events under the same lock.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/step/agent.hpp"
#include "core/step/messages.hpp"

namespace covernet::core {

class MissionDashboardFeed {
 public:
  MissionDashboardFeed(const MissionDashboardFeed&) = delete;
  MissionDashboardFeed& operator=(const MissionDashboardFeed&) = delete;

  // A "telemetry" event when the agent's segment, role or activity changed.
  void on_telemetry(const std::string& agent, const Telemetry& telemetry, double t);
  // A "counters" event at step * dt when the agent's counters changed.
  void on_step_done(const std::string& agent, std::uint64_t step, const AgentCounters& counters);
  // A bundle transfer or custody ack seen on the bus (the area feed measures its links with them).
  void on_hop(const Envelope& envelope);
  // The "end" event, at the latest time any input carried.
  void publish_end();

 protected:
  MissionDashboardFeed(DashboardHub& hub, double dt) : hub_(hub), dt_(dt) {}
  virtual ~MissionDashboardFeed() = default;

  // Called with mutex_ held after a new segment or any step-done report at
  // sim time t (the area feed derives its links' state here).
  virtual void after_agent_report(double /*t*/) {}
  // Caller holds mutex_: an agent's counters changed / a hop was seen / "end" is next.
  virtual void after_counters(const std::string& /*agent*/, const AgentCounters& /*counters*/) {}
  virtual void after_hop(const Envelope& /*envelope*/) {}
  virtual void before_end(double /*t*/) {}
  // Caller holds mutex_.
  void note_time(double t);
  // The latest segment of each agent; caller holds mutex_.
  const std::map<std::string, Telemetry>& motion() const { return motion_; }

  DashboardHub& hub_;
  std::mutex mutex_;

 private:
  double dt_;
  std::map<std::string, Telemetry> motion_;
  std::map<std::string, AgentCounters> counters_;
  double latest_t_ = 0.0;
};

}  // namespace covernet::core
