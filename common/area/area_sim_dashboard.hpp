#pragma once
// The dashboard's event log of an area mission run by `covernet sim`: the
// same AreaDashboardFeed the ground station process feeds, fed here from
// every agent's step output (its telemetry, hops and counters, what the
// station's MissionMonitor reads off the bus in a distributed run) and the
// station's new reports and MSCR rows after each of its steps. `covernet
// replay` then shows a simulated mission, e.g. a swarm too large to run on
// one host.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "area/area_dashboard_feed.hpp"
#include "area/area_mission.hpp"
#include "area/ground_station_agent.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

class AreaSimDashboard {
 public:
  // Throws std::runtime_error naming the log if it cannot be written.
  AreaSimDashboard(const AreaMission& mission, const std::filesystem::path& event_log);

  // The station to read reports and MSCR rows from, once it exists.
  void watch_station(const GroundStationAgent& station, const std::string& id);
  // After each agent's step (InProcessRunner::ObserveFn).
  void observe(const std::string& agent, std::uint64_t step, const StepOutput& out);
  // "end", then the log is flushed.
  void finish();

 private:
  void after_station_step();

  DashboardHub hub_;
  AreaDashboardFeed feed_;
  const GroundStationAgent* station_ = nullptr;
  std::string station_id_;
  std::size_t reports_seen_ = 0;
  std::size_t rows_seen_ = 0;
};

}  // namespace covernet::core
