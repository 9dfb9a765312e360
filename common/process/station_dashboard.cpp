#include "process/station_dashboard.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "core/dashboard/event_log.hpp"
#include "core/io/atomic_file.hpp"

namespace covernet::process {

namespace {
core::DashboardHubOptions hub_options(const std::filesystem::path& run_dir) {
  core::DashboardHubOptions o;
  o.log_path = run_dir / core::kDashboardEventLog;
  return o;
}
}  // namespace

StationDashboard::StationDashboard(const std::filesystem::path& run_dir)
    : run_dir_(run_dir), hub_(hub_options(run_dir)) {}

StationDashboard::~StationDashboard() {
  // The owner's feed is gone by now: only stop watching and serving.
  monitor_.reset();
  if (server_) server_->stop();
}

void StationDashboard::start(const dds::Participant& participant, const std::vector<std::string>& agents,
                             core::MissionDashboardFeed& feed, const std::optional<core::HttpAddress>& http) {
  feed_ = &feed;
  dds::MissionMonitorCallbacks callbacks;
  callbacks.telemetry = [&feed](const std::string& agent, const core::Telemetry& tel, double t) {
    feed.on_telemetry(agent, tel, t);
  };
  callbacks.step_done = [&feed](const std::string& agent, std::uint64_t step, const core::AgentCounters& c) {
    feed.on_step_done(agent, step, c);
  };
  callbacks.hop = [&feed](const core::Envelope& e) { feed.on_hop(e); };
  monitor_ = std::make_unique<dds::MissionMonitor>(participant, agents, std::move(callbacks));
  if (!http) return;
  server_ = std::make_unique<web::DashboardServer>(hub_);
  // The default port may be taken (another mission): any free one will do, it is printed.
  const core::HttpAddress bound = server_->start(*http, /*fallback_to_any_port=*/true);
  core::write_file_atomically(run_dir_ / "dashboard" / "address", bound.url() + "\n");
  spdlog::info("dashboard: {}", bound.url());
}

void StationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  if (finished_) return;
  finished_ = true;
  // The clock had every last step-done report before it said stop; ours may
  // still be on the way.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  monitor_.reset();  // takes what has arrived, then stops
  if (feed_) feed_->publish_end();
  hub_.flush();
  if (server_) {
    // Open pages get the end event before the streams close; a late page can
    // still load the final state while we linger.
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(linger_s, 0.3));
    while (std::chrono::steady_clock::now() < until && !(stop && stop->load())) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    server_->stop();
  }
}

void StationDashboard::finish_in_destructor() noexcept {
  try {
    finish();
  } catch (const std::exception& e) {
    spdlog::warn("dashboard: {}", e.what());
  }
}

}  // namespace covernet::process
