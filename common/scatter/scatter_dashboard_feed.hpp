#pragma once
// Turns what a scatter mission's ground station learns into dashboard events:
// the mission once (candidate grid, drones and their homes, planner, sensors
// planned), each drone's motion segments (only when they change; an outbound
// segment ends at the drone's current target), every agent's counters (only
// when they change; both from MissionDashboardFeed), and one "drop" per
// recorded drop (target, true landing, delta, cumulative delta). Monitoring
// only; it never touches the agents.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/mission_dashboard_feed.hpp"
#include "core/step/agent.hpp"
#include "core/step/messages.hpp"
#include "scatter/planner/scatter_drop.hpp"
#include "scatter/scatter_mission.hpp"

namespace covernet::core {

class ScatterDashboardFeed : public MissionDashboardFeed {
 public:
  ScatterDashboardFeed(const ScatterMission& mission, DashboardHub& hub);

  // {kind: "scatter", name, method, sensors, grid, spacing, dt,
  //  candidates: [[x, y]], agents: [{id, role, home?}]}
  void publish_mission();
  // Each sensor once, however often it is passed (a restarted station re-reads its record).
  void on_drops(const std::vector<ScatterDrop>& drops);

 private:
  const ScatterMission& mission_;
  std::set<std::uint64_t> sensors_published_;
};

}  // namespace covernet::core
