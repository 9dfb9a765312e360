#pragma once
// Turns what the ground station learns during an area mission into dashboard
// events: the mission's description once, each agent's motion segments (only
// when they change), its counters (only when they change), the finest blocks
// as they are first sensed, MSCR rows, and the links' up/down state, which it
// derives from the agents' segments with the scenario's link specs (range and
// outages, as the contact model decides). Telemetry, counters and "end" come
// from MissionDashboardFeed. Monitoring only; it never touches the agents.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/step/agent.hpp"
#include "core/step/messages.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/mission_dashboard_feed.hpp"
#include "core/dtn/report_log.hpp"
#include "area/area_mission.hpp"
#include "core/mscr/block_grid.hpp"
#include "core/mscr/mscr_timeline.hpp"

namespace covernet::core {

class AreaDashboardFeed : public MissionDashboardFeed {
 public:
  AreaDashboardFeed(const AreaMission& mission, DashboardHub& hub);

  // The "mission" event: area, grid depth, agents (with display positions
  // for the fixed ones) and links with their ranges.
  void publish_mission();
  void on_reports(const std::vector<LoggedReport>& reports);
  void on_mscr_rows(const std::vector<MscrRow>& rows);

  struct Link {
    std::string a;
    std::string b;
    LinkSpec spec;
  };
  const std::vector<Link>& links() const { return links_; }

 private:
  // Publishes the links whose up/down state changed at t.
  void after_agent_report(double t) override;

  const AreaMission& mission_;
  BlockGrid grid_;
  std::vector<Link> links_;
  std::map<std::string, bool> link_up_;
  std::set<std::uint64_t> sensed_blocks_;
};

}  // namespace covernet::core
