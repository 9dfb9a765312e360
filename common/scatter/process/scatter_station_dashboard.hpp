#pragma once
// A scatter mission's ground-station dashboard: records the event stream into
// <run>/dashboard/events.jsonl and, when given an address, serves the page.
// Fed from the station's step hook (the planner's recorded drops) and from a
// MissionMonitor (the drones' segments, every agent's counters); the step
// hook only queues events. Nothing here can change what the planner computes.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <optional>

#include "core/dashboard/http_address.hpp"
#include "process/station_dashboard.hpp"
#include "scatter/scatter_dashboard_feed.hpp"
#include "scatter/scatter_mission.hpp"
#include "scatter/scatter_planner_agent.hpp"

namespace covernet::process {

class ScatterStationDashboard {
 public:
  ScatterStationDashboard(const core::ScatterMission& mission, const dds::Participant& participant,
                          const core::ScatterPlannerAgent& planner, const std::filesystem::path& run_dir,
                          const std::optional<core::HttpAddress>& http);
  ~ScatterStationDashboard();

  // After each planner step: publishes the drops recorded since the last call.
  void after_step();
  // See StationDashboard::finish.
  void finish(double linger_s = 0.0, const std::atomic<bool>* stop = nullptr);

 private:
  const core::ScatterPlannerAgent& planner_;
  StationDashboard service_;
  core::ScatterDashboardFeed feed_;
  std::size_t drops_seen_ = 0;
};

}  // namespace covernet::process
