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

#include "area/area_mission.hpp"
#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/link_packets.hpp"
#include "core/dashboard/link_quality_tracker.hpp"
#include "core/dashboard/mission_dashboard_feed.hpp"
#include "core/dtn/report_log.hpp"
#include "core/mscr/block_grid.hpp"
#include "core/mscr/mscr_timeline.hpp"
#include "core/step/agent.hpp"
#include "core/step/messages.hpp"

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
    std::string key;  // the scenario's: sn_gn, gn_gateway, gateway_ground
  };
  const std::vector<Link>& links() const { return links_; }

  // The links' real packets so far (from the --netns launcher's counts).
  void on_link_packets(const std::vector<LinkPackets>& packets);
  // Every link's figures now (for the run summary).
  std::vector<LinkQuality> link_quality();

  // Sim seconds between two "link_quality" events of one link (at most).
  static constexpr double kLinkQualityInterval = 2.0;

 private:
  // Publishes the links whose up/down state changed at t, and (every
  // kLinkQualityInterval) those whose measured figures changed.
  void after_agent_report(double t) override;
  void after_counters(const std::string& agent, const AgentCounters& counters) override;
  void after_hop(const Envelope& envelope) override;
  void before_end(double t) override;
  void publish_link_quality(double t);

  const AreaMission& mission_;
  BlockGrid grid_;
  std::vector<Link> links_;
  std::map<std::string, bool> link_up_;
  LinkQualityTracker quality_;
  double quality_published_at_ = -1e300;
  std::set<std::uint64_t> sensed_blocks_;
};

}  // namespace covernet::core
