#pragma once
// Turns what the ground station learns during an area mission into dashboard
// events: the mission's description once, each agent's motion segments (only
// when they change), its counters (only when they change), the finest blocks
// as they are first sensed, MSCR rows, and the links' up/down state, which it
// derives from the agents' segments with the scenario's link specs (range and
// outages, as the contact model decides). Thread-safe: the step loop and the
// monitor thread both feed it. Monitoring only; it never touches the agents.

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/agents/agent.hpp"
#include "core/agents/messages.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/dtn/report_log.hpp"
#include "core/mission/area_mission.hpp"
#include "core/mscr/block_grid.hpp"
#include "core/mscr/mscr_timeline.hpp"

namespace covernet::core {

class AreaDashboardFeed {
 public:
  AreaDashboardFeed(const AreaMission& mission, DashboardHub& hub);

  // The "mission" event: area, grid depth, agents (with display positions
  // for the fixed ones) and links with their ranges.
  void publish_mission();
  void on_telemetry(const std::string& agent, const Telemetry& telemetry, double t);
  void on_step_done(const std::string& agent, std::uint64_t step, const AgentCounters& counters);
  void on_reports(const std::vector<LoggedReport>& reports);
  void on_mscr_rows(const std::vector<MscrRow>& rows);
  // The "end" event, at the latest time any input carried.
  void publish_end();

  struct Link {
    std::string a;
    std::string b;
    LinkSpec spec;
  };
  const std::vector<Link>& links() const { return links_; }

 private:
  void update_links(double t);  // caller holds mutex_

  const AreaMission& mission_;
  DashboardHub& hub_;
  BlockGrid grid_;
  std::vector<Link> links_;
  std::mutex mutex_;
  std::map<std::string, Telemetry> motion_;
  std::map<std::string, AgentCounters> counters_;
  std::map<std::string, bool> link_up_;
  std::set<std::uint64_t> sensed_blocks_;
  double latest_t_ = 0.0;
};

}  // namespace covernet::core
