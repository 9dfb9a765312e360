#pragma once
// A ropeway mission's ground-station dashboard: records the event stream into
// <run>/dashboard/events.jsonl and, when given an address, serves the page.
// Fed from the station's step hook (its coverage rows, the points' C_u, the
// cameras lost, from RopewayStationAgent::state()) and from a MissionMonitor
// (every agent's segments and counters); the step hook only queues events.
// Nothing here can change what the station computes.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <optional>

#include "core/dashboard/http_address.hpp"
#include "process/station_dashboard.hpp"
#include "ropeway/ropeway_dashboard_feed.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_station_agent.hpp"

namespace covernet::process {

class RopewayStationDashboard {
 public:
  RopewayStationDashboard(const core::RopewayMission& mission, const dds::Participant& participant,
                          const core::RopewayStationAgent& station, const std::filesystem::path& run_dir,
                          const std::optional<core::HttpAddress>& http);
  ~RopewayStationDashboard();

  // After each station step: what it learned in that step.
  void after_step();
  // The station's final C_u and H1..H5, then see StationDashboard::finish.
  void finish(double linger_s = 0.0, const std::atomic<bool>* stop = nullptr);

 private:
  const core::RopewayStationAgent& station_;
  StationDashboard service_;
  core::RopewayDashboardFeed feed_;
  std::size_t rows_seen_ = 0;
  std::size_t lost_seen_ = 0;
};

}  // namespace covernet::process
