#pragma once
// What every mission kind's ground-station dashboard shares: the hub that
// records <run>/dashboard/events.jsonl, the MissionMonitor that watches the
// bus for the feed (every agent's segments and counters), and (given an
// address) the web server. A mission's feed publishes into hub(); start()
// begins watching and serving once the feed has published the mission;
// finish() drains the monitor, lets the feed say "end", and stops serving
// after the linger time. Each mission kind's station dashboard holds one of
// these and its own feed, and adds what only its station knows.

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/http_address.hpp"
#include "core/dashboard/mission_dashboard_feed.hpp"
#include "dds/mission_monitor.hpp"
#include "web/dashboard_server.hpp"

namespace covernet::process {

class StationDashboard {
 public:
  // Throws std::runtime_error if the event log cannot be written.
  explicit StationDashboard(const std::filesystem::path& run_dir);
  ~StationDashboard();
  StationDashboard(const StationDashboard&) = delete;
  StationDashboard& operator=(const StationDashboard&) = delete;

  core::DashboardHub& hub() { return hub_; }
  // The monitor hands every agent's segments and counters to `feed`, which
  // must live until finish(). Writes <run_dir>/dashboard/address (the page's
  // URL) once serving. agents: every agent id of the mission (whose envelopes to watch).
  void start(const dds::Participant& participant, const std::vector<std::string>& agents,
             core::MissionDashboardFeed& feed,
             const std::optional<core::HttpAddress>& http);
  // The mission is over: what the monitor has is taken, the feed publishes
  // "end", the log is flushed; the page stays up `linger_s` more seconds (or
  // until *stop is set), then serving stops. Only the first call acts.
  void finish(double linger_s = 0.0, const std::atomic<bool>* stop = nullptr);
  // finish() for an owner's destructor: an error is logged, not thrown.
  void finish_in_destructor() noexcept;
  bool finished() const { return finished_; }

 private:
  std::filesystem::path run_dir_;
  core::DashboardHub hub_;
  std::unique_ptr<dds::MissionMonitor> monitor_;
  std::unique_ptr<web::DashboardServer> server_;
  core::MissionDashboardFeed* feed_ = nullptr;
  bool finished_ = false;
};

}  // namespace covernet::process
