#include "ropeway/process/ropeway_station_dashboard.hpp"

namespace covernet::process {

RopewayStationDashboard::RopewayStationDashboard(const core::RopewayMission& mission,
                                                 const dds::Participant& participant,
                                                 const core::RopewayStationAgent& station,
                                                 const std::filesystem::path& run_dir,
                                                 const std::optional<core::HttpAddress>& http)
    : station_(station), service_(run_dir), feed_(mission, service_.hub()) {
  feed_.publish_mission();
  service_.start(participant, core::agent_ids(mission.agents()), feed_, http);
}

RopewayStationDashboard::~RopewayStationDashboard() { service_.finish_in_destructor(); }

void RopewayStationDashboard::after_step() {
  // state() computes every point's C_u: only when a row or a loss is new
  // (the cameras' motion reaches the feed through the monitor meanwhile).
  if (station_.rows().size() == rows_seen_ && station_.lost().size() == lost_seen_) return;
  rows_seen_ = station_.rows().size();
  lost_seen_ = station_.lost().size();
  feed_.on_station(station_.state());
}

void RopewayStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  if (!service_.finished()) feed_.on_final_state(station_.state());
  service_.finish(linger_s, stop);
}

}  // namespace covernet::process
