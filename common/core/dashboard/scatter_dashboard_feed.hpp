#pragma once
// Turns what a scatter mission's ground station learns into dashboard events:
// the mission once (candidate grid, drones and their homes, planner, sensors
// planned), each drone's motion segments (only when they change; an outbound
// segment ends at the drone's current target), every agent's counters (only
// when they change), and one "drop" per recorded drop (target, true landing,
// delta, cumulative delta). Thread-safe: the step loop and the monitor thread
// both feed it. Monitoring only; it never touches the agents.

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/agents/agent.hpp"
#include "core/agents/messages.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/mission/scatter_mission.hpp"
#include "core/scatter/scatter_drop.hpp"

namespace covernet::core {

class ScatterDashboardFeed {
 public:
  ScatterDashboardFeed(const ScatterMission& mission, DashboardHub& hub);

  // {kind: "scatter", name, method, sensors, grid, spacing, dt,
  //  candidates: [[x, y]], agents: [{id, role, home?}]}
  void publish_mission();
  void on_telemetry(const std::string& agent, const Telemetry& telemetry, double t);
  void on_step_done(const std::string& agent, std::uint64_t step, const AgentCounters& counters);
  // Each sensor once, however often it is passed (a restarted station re-reads its record).
  void on_drops(const std::vector<ScatterDrop>& drops);
  // The "end" event, at the latest time any input carried.
  void publish_end();

 private:
  const ScatterMission& mission_;
  DashboardHub& hub_;
  std::mutex mutex_;
  std::map<std::string, Telemetry> motion_;
  std::map<std::string, AgentCounters> counters_;
  std::set<std::uint64_t> sensors_published_;
  double latest_t_ = 0.0;
};

}  // namespace covernet::core
