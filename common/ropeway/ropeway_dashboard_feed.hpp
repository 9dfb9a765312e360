#pragma once
// Turns what a ropeway mission's ground station knows (RopewayStationAgent::
// state()) into dashboard events: the mission once (monitoring points with
// their quotas, merged points, ropes with their cameras), one "coverage"
// event per coverage row (H1..H5 over [0, t], observations), the points' C_u
// whenever it changed ("points"), each camera the clock declared dead once
// ("camera_lost"), and the cameras' motion; telemetry, counters and "end"
// come from MissionDashboardFeed. Monitoring only; it never touches the agents.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/coverage/coverage_functions.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/mission_dashboard_feed.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_station_agent.hpp"

namespace covernet::core {

class RopewayDashboardFeed : public MissionDashboardFeed {
 public:
  RopewayDashboardFeed(const RopewayMission& mission, DashboardHub& hub);

  // {kind: "ropeway", name, method, schedule, horizon, dt, range,
  //  points: [[x, y, z]], quotas: [α_u], quota_tolerance, merged: [[x, y, z]],
  //  ropes: [{camera, a, b}] (a, b: indices into merged), agents: [{id, role, rope?}]}
  void publish_mission();
  // The rows, losses and C_u the station has added since the last call, and
  // its cameras' latest motion. Cheap when nothing is new.
  void on_station(const RopewayState& state);
  // After the last step: C_u and H1..H5 of the final state, as coverage.json
  // reports them, when they differ from the last row (a row is only made when
  // observations arrive).
  void on_final_state(const RopewayState& state);

 private:
  void publish_points(const RopewayState& state);  // caller holds mutex_

  const RopewayMission& mission_;
  std::size_t rows_seen_ = 0;
  std::size_t lost_seen_ = 0;
  std::vector<double> points_published_;
  std::optional<CoverageScores> scores_published_;
};

}  // namespace covernet::core
