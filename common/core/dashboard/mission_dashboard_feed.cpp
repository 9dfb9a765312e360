#include "core/dashboard/mission_dashboard_feed.hpp"

#include <algorithm>

#include "core/dashboard/dashboard_json.hpp"

namespace covernet::core {

void MissionDashboardFeed::note_time(double t) { latest_t_ = std::max(latest_t_, t); }

void MissionDashboardFeed::on_telemetry(const std::string& agent, const Telemetry& telemetry, double t) {
  std::lock_guard lock(mutex_);
  auto it = motion_.find(agent);
  if (it != motion_.end() && it->second == telemetry) return;
  motion_[agent] = telemetry;
  note_time(t);
  hub_.publish("telemetry", t,
               {{"agent", agent},
                {"role", telemetry.role},
                {"activity", telemetry.activity},
                {"segment", segment_json(telemetry.motion)}});
  after_agent_report(t);
}

void MissionDashboardFeed::on_step_done(const std::string& agent, std::uint64_t step,
                                        const AgentCounters& counters) {
  std::lock_guard lock(mutex_);
  const double t = static_cast<double>(step) * dt_;
  note_time(t);
  auto it = counters_.find(agent);
  if (it == counters_.end() || !(it->second == counters)) {
    counters_[agent] = counters;
    hub_.publish("counters", t, {{"agent", agent}, {"counters", counters_json(counters)}});
    after_counters(agent, counters);
  }
  after_agent_report(t);
}

void MissionDashboardFeed::on_hop(const Envelope& envelope) {
  std::lock_guard lock(mutex_);
  after_hop(envelope);
}

void MissionDashboardFeed::publish_end() {
  std::lock_guard lock(mutex_);
  before_end(latest_t_);
  hub_.publish("end", latest_t_);
}

}  // namespace covernet::core
