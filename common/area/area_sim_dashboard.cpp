#include "area/area_sim_dashboard.hpp"

#include <variant>
#include <vector>

namespace covernet::core {

namespace {
DashboardHubOptions log_only(const std::filesystem::path& event_log) {
  DashboardHubOptions o;
  o.log_path = event_log;
  return o;
}
}  // namespace

AreaSimDashboard::AreaSimDashboard(const AreaMission& mission, const std::filesystem::path& event_log)
    : hub_(log_only(event_log)), feed_(mission, hub_) {
  feed_.publish_mission();
}

void AreaSimDashboard::watch_station(const GroundStationAgent& station, const std::string& id) {
  station_ = &station;
  station_id_ = id;
}

void AreaSimDashboard::observe(const std::string& agent, std::uint64_t step, const StepOutput& out) {
  for (const Envelope& e : out.outbox) {
    if (const auto* telemetry = std::get_if<Telemetry>(&e.payload)) {
      feed_.on_telemetry(e.from, *telemetry, e.sent_at);
    } else if (std::holds_alternative<BundleTransfer>(e.payload) ||
               std::holds_alternative<CustodyAck>(e.payload)) {
      feed_.on_hop(e);
    }
  }
  feed_.on_step_done(agent, step, out.counters);
  if (station_ != nullptr && agent == station_id_) after_station_step();
}

void AreaSimDashboard::after_station_step() {
  const auto& accepted = station_->accepted();
  if (accepted.size() > reports_seen_) {
    feed_.on_reports(std::vector<LoggedReport>(accepted.begin() + static_cast<std::ptrdiff_t>(reports_seen_),
                                               accepted.end()));
    reports_seen_ = accepted.size();
  }
  const auto& rows = station_->timeline().rows();
  if (rows.size() > rows_seen_) {
    feed_.on_mscr_rows(
        std::vector<MscrRow>(rows.begin() + static_cast<std::ptrdiff_t>(rows_seen_), rows.end()));
    rows_seen_ = rows.size();
  }
}

void AreaSimDashboard::finish() {
  feed_.publish_end();
  hub_.flush();
}

}  // namespace covernet::core
