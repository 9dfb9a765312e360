#include "process/ground_station_dashboard.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "core/dashboard/event_log.hpp"

namespace covernet::process {

namespace {
core::DashboardHubOptions hub_options(const std::filesystem::path& run_dir) {
  core::DashboardHubOptions o;
  o.log_path = run_dir / core::kDashboardEventLog;
  return o;
}
}  // namespace

GroundStationDashboard::GroundStationDashboard(const core::AreaMission& mission, const dds::Participant& participant,
                                               const core::GroundStationAgent& station,
                                               const std::filesystem::path& run_dir,
                                               const std::optional<core::HttpAddress>& http)
    : station_(station), hub_(hub_options(run_dir)), feed_(mission, hub_) {
  feed_.publish_mission();
  // A restarted station starts its log over with what it already holds.
  feed_.on_reports(station.accepted());
  feed_.on_mscr_rows(station.timeline().rows());
  reports_seen_ = station.accepted().size();
  dds::MissionMonitorCallbacks callbacks;
  callbacks.telemetry = [this](const std::string& agent, const core::Telemetry& tel, double t) {
    feed_.on_telemetry(agent, tel, t);
  };
  callbacks.step_done = [this](const std::string& agent, std::uint64_t step, const core::AgentCounters& c) {
    feed_.on_step_done(agent, step, c);
  };
  monitor_ = std::make_unique<dds::MissionMonitor>(participant, std::move(callbacks));
  if (http) {
    server_ = std::make_unique<web::DashboardServer>(hub_);
    // The default port may be taken (another mission): any free one will do, it is printed.
    const core::HttpAddress bound = server_->start(*http, /*fallback_to_any_port=*/true);
    std::ofstream(run_dir / "dashboard" / "address") << bound.url() << "\n";
    spdlog::info("dashboard: {}", bound.url());
  }
}

GroundStationDashboard::~GroundStationDashboard() {
  try {
    if (!finished_) finish();
  } catch (const std::exception& e) {
    spdlog::warn("dashboard: {}", e.what());
  }
}

void GroundStationDashboard::after_step(const std::vector<core::MscrRow>& new_rows) {
  const auto& accepted = station_.accepted();
  if (accepted.size() > reports_seen_) {
    feed_.on_reports(std::vector<core::LoggedReport>(accepted.begin() + static_cast<std::ptrdiff_t>(reports_seen_), accepted.end()));
    reports_seen_ = accepted.size();
  }
  feed_.on_mscr_rows(new_rows);
}

void GroundStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  finished_ = true;
  // The clock had every last step-done report before it said stop; ours may
  // still be on the way.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  monitor_.reset();  // takes what has arrived, then stops
  feed_.publish_end();
  hub_.flush();
  if (server_) {
    // Open pages get the end event before the streams close; a late page can
    // still load the final state while we linger.
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(linger_s, 0.3));
    while (std::chrono::steady_clock::now() < until && !(stop && stop->load())) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    server_->stop();
  }
}

}  // namespace covernet::process
