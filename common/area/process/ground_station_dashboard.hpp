#pragma once
// An area mission's ground-station dashboard: records the event stream into
// <run>/dashboard/events.jsonl and, when given an address, serves the page.
// Fed from the station's step hook (MSCR rows, new reports) and from a
// MissionMonitor (segments, counters of every agent); the step hook only
// queues events. Nothing here can change what the station computes.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>

#include "area/area_dashboard_feed.hpp"
#include "area/area_mission.hpp"
#include "area/ground_station_agent.hpp"
#include "core/dashboard/http_address.hpp"
#include "process/link_packets_watcher.hpp"
#include "process/station_dashboard.hpp"

namespace covernet::process {

class GroundStationDashboard {
 public:
  // Writes <run_dir>/dashboard/address (the page's URL) once serving.
  GroundStationDashboard(const core::AreaMission& mission, const dds::Participant& participant,
                         const core::GroundStationAgent& station, const std::filesystem::path& run_dir,
                         const std::optional<core::HttpAddress>& http);
  // Publishes the end of the mission, stops serving, flushes the log.
  ~GroundStationDashboard();

  // After each station step.
  void after_step(const std::vector<core::MscrRow>& new_rows);
  // The mission is over: last counters in, "end" published; the page stays
  // up `linger_s` more seconds (or until *stop is set), then serving stops.
  // Each link's final figures go to <run_dir>/dashboard/links.json (the run summary's).
  void finish(double linger_s = 0.0, const std::atomic<bool>* stop = nullptr);

 private:
  std::filesystem::path run_dir_;
  const core::GroundStationAgent& station_;
  StationDashboard service_;
  core::AreaDashboardFeed feed_;
  std::unique_ptr<LinkPacketsWatcher> packets_;
  std::size_t reports_seen_ = 0;
};

}  // namespace covernet::process
