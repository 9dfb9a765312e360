#include "process/scatter_station_dashboard.hpp"

#include <spdlog/spdlog.h>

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
  dds::MissionMonitorCallbacks callbacks;
  callbacks.telemetry = [this](const std::string& agent, const core::Telemetry& tel, double t) {
    feed_.on_telemetry(agent, tel, t);
  };
  callbacks.step_done = [this](const std::string& agent, std::uint64_t step, const core::AgentCounters& c) {
    feed_.on_step_done(agent, step, c);
  };
  service_.start(participant, std::move(callbacks), http);
}

ScatterStationDashboard::~ScatterStationDashboard() {
  try {
    finish();
  } catch (const std::exception& e) {
    spdlog::warn("dashboard: {}", e.what());
  }
}

void ScatterStationDashboard::after_step() {
  const auto& drops = planner_.drops();
  if (drops.size() <= drops_seen_) return;
  feed_.on_drops(std::vector<core::ScatterDrop>(drops.begin() + static_cast<std::ptrdiff_t>(drops_seen_), drops.end()));
  drops_seen_ = drops.size();
}

void ScatterStationDashboard::finish(double linger_s, const std::atomic<bool>* stop) {
  service_.finish([this] { feed_.publish_end(); }, linger_s, stop);
}

}  // namespace covernet::process
