#include "scatter/process/scatter_station_dashboard.hpp"

#include <vector>

namespace covernet::process {

ScatterStationDashboard::ScatterStationDashboard(const core::ScatterMission& mission,
                                                 const dds::Participant& participant,
                                                 const core::ScatterPlannerAgent& planner,
                                                 const std::filesystem::path& run_dir,
                                                 const std::optional<core::HttpAddress>& http)
    : planner_(planner), service_(run_dir), feed_(mission, service_.hub()) {
  feed_.publish_mission();
  // A restarted station starts its log over with what it already holds.
  after_step();
  service_.start(participant, core::agent_ids(mission.agents()), feed_, http);
}

ScatterStationDashboard::~ScatterStationDashboard() { service_.finish_in_destructor(); }

void ScatterStationDashboard::after_step() {
  const auto& drops = planner_.drops();
  if (drops.size() <= drops_seen_) return;
  feed_.on_drops(
      std::vector<core::ScatterDrop>(drops.begin() + static_cast<std::ptrdiff_t>(drops_seen_), drops.end()));
  drops_seen_ = drops.size();
}

void ScatterStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  service_.finish(linger_s, stop);
}

}  // namespace covernet::process
