#include "area/process/ground_station_dashboard.hpp"

#include <spdlog/spdlog.h>

#include <vector>

#include "area/mission_summary.hpp"

namespace covernet::process {

GroundStationDashboard::GroundStationDashboard(const core::AreaMission& mission,
                                               const dds::Participant& participant,
                                               const core::GroundStationAgent& station,
                                               const std::filesystem::path& run_dir,
                                               const std::optional<core::HttpAddress>& http)
    : run_dir_(run_dir), station_(station), service_(run_dir), feed_(mission, service_.hub()) {
  feed_.publish_mission();
  // A restarted station starts its log over with what it already holds.
  feed_.on_reports(station.accepted());
  feed_.on_mscr_rows(station.timeline().rows());
  reports_seen_ = station.accepted().size();
  service_.start(participant, core::agent_ids(mission.agents()), feed_, http);
  packets_ = std::make_unique<LinkPacketsWatcher>(
      run_dir, [this](const std::vector<core::LinkPackets>& p) { feed_.on_link_packets(p); });
}

GroundStationDashboard::~GroundStationDashboard() {
  packets_.reset();
  service_.finish_in_destructor();
}

void GroundStationDashboard::after_step(const std::vector<core::MscrRow>& new_rows) {
  const auto& accepted = station_.accepted();
  if (accepted.size() > reports_seen_) {
    feed_.on_reports(std::vector<core::LoggedReport>(
        accepted.begin() + static_cast<std::ptrdiff_t>(reports_seen_), accepted.end()));
    reports_seen_ = accepted.size();
  }
  feed_.on_mscr_rows(new_rows);
}

void GroundStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  if (service_.finished()) return;
  packets_.reset();  // its last reading goes out before "end"
  service_.finish(linger_s, stop);
  nlohmann::json links = nlohmann::json::array();
  for (const core::LinkQuality& q : feed_.link_quality()) links.push_back(core::to_json(q));
  try {
    core::write_text_file(run_dir_ / core::kLinksFile, links.dump(1) + "\n");
  } catch (const std::exception& e) {
    spdlog::warn("dashboard: {}", e.what());
  }
}

}  // namespace covernet::process
