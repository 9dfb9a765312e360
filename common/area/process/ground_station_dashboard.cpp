#include "area/process/ground_station_dashboard.hpp"

#include <vector>

namespace covernet::process {

GroundStationDashboard::GroundStationDashboard(const core::AreaMission& mission, const dds::Participant& participant,
                                               const core::GroundStationAgent& station,
                                               const std::filesystem::path& run_dir,
                                               const std::optional<core::HttpAddress>& http)
    : station_(station), service_(run_dir), feed_(mission, service_.hub()) {
  feed_.publish_mission();
  // A restarted station starts its log over with what it already holds.
  feed_.on_reports(station.accepted());
  feed_.on_mscr_rows(station.timeline().rows());
  reports_seen_ = station.accepted().size();
  service_.start(participant, feed_, http);
}

GroundStationDashboard::~GroundStationDashboard() { service_.finish_in_destructor(); }

void GroundStationDashboard::after_step(const std::vector<core::MscrRow>& new_rows) {
  const auto& accepted = station_.accepted();
  if (accepted.size() > reports_seen_) {
    feed_.on_reports(std::vector<core::LoggedReport>(accepted.begin() + static_cast<std::ptrdiff_t>(reports_seen_), accepted.end()));
    reports_seen_ = accepted.size();
  }
  feed_.on_mscr_rows(new_rows);
}

void GroundStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  service_.finish(linger_s, stop);
}

}  // namespace covernet::process
