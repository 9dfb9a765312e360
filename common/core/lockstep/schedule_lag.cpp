#include "core/lockstep/schedule_lag.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace covernet::core {

namespace {
// Nearest rank: the smallest lag that `q` of the steps do not exceed.
double percentile(std::vector<double> sorted_copy, double q) {
  std::sort(sorted_copy.begin(), sorted_copy.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted_copy.size())));
  return sorted_copy[std::clamp<std::size_t>(rank, 1, sorted_copy.size()) - 1];
}
}  // namespace

ScheduleLag::ScheduleLag(std::size_t agents, double step_wall_s)
    : step_wall_s_(step_wall_s), reported_(agents), lost_(agents, false) {
  if (!(step_wall_s > 0.0)) throw std::invalid_argument("ScheduleLag: a step must take some wall time");
}

void ScheduleLag::report(std::size_t agent, std::uint64_t step, double now_s) {
  std::optional<std::uint64_t>& newest = reported_.at(agent);
  if (newest && step <= *newest) return;
  newest = step;
  std::optional<std::uint64_t> all_through;  // the oldest newest report of the live agents
  for (std::size_t i = 0; i < reported_.size(); ++i) {
    if (lost_[i]) continue;
    if (!reported_[i]) return;
    all_through = all_through ? std::min(*all_through, *reported_[i]) : *reported_[i];
  }
  if (all_through) close_steps_through(*all_through, now_s);
}

void ScheduleLag::lose(std::size_t agent) { lost_.at(agent) = true; }

void ScheduleLag::close_steps_through(std::uint64_t step, double now_s) {
  std::uint64_t next = done_through_ ? *done_through_ + 1 : 0;
  if (next > step) return;
  for (; next <= step; ++next) {
    const double due = static_cast<double>(next) * step_wall_s_;
    lags_.push_back(std::max(0.0, now_s - due));
  }
  done_through_ = step;
  latest_ = lags_.back();
}

nlohmann::json to_json(const ScheduleLagSummary& lag) {
  return {{"steps", lag.steps},        {"step_wall_ms", lag.step_wall_s * 1e3},
          {"p50_ms", lag.p50_s * 1e3}, {"p99_ms", lag.p99_s * 1e3},
          {"max_ms", lag.max_s * 1e3}, {"p99_steps", lag.p99_steps()},
          {"kept_up", lag.kept_up()}};
}

std::string pace_line(const ScheduleLagSummary& lag) {
  char text[200];
  std::snprintf(text, sizeof text,
                "pace     step lag p50 %.1f ms, p99 %.1f ms, max %.1f ms (a step is %.1f ms): %s\n",
                lag.p50_s * 1e3, lag.p99_s * 1e3, lag.max_s * 1e3, lag.step_wall_s * 1e3,
                lag.kept_up() ? "kept up" : "fell behind (p99 over one step)");
  return text;
}

ScheduleLagSummary ScheduleLag::summary() const {
  ScheduleLagSummary s;
  s.step_wall_s = step_wall_s_;
  s.steps = lags_.size();
  if (lags_.empty()) return s;
  s.p50_s = percentile(lags_, 0.50);
  s.p99_s = percentile(lags_, 0.99);
  s.max_s = *std::max_element(lags_.begin(), lags_.end());
  return s;
}

}  // namespace covernet::core
