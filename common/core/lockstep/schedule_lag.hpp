#pragma once
// How far a real-time run fell behind its wall-clock schedule. Step k is due
// k x step_wall_s after the start; it is done once every agent has reported
// it or a later step (a process that falls behind skips to the newest tick),
// and its lag is how much later than due that was. Summarised as p50, p99 and
// max, in seconds and in steps of the schedule.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace covernet::core {

struct ScheduleLagSummary {
  std::uint64_t steps = 0;  // steps done (with a lag)
  double step_wall_s = 0.0;
  double p50_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
  double p99_steps() const { return step_wall_s > 0.0 ? p99_s / step_wall_s : 0.0; }
  // Whether the run kept up: p99 lag under one step.
  bool kept_up() const { return p99_s < step_wall_s; }
};

// summary.json's "schedule_lag": steps, step_wall_ms, p50_ms, p99_ms, max_ms,
// p99_steps, kept_up.
nlohmann::json to_json(const ScheduleLagSummary& lag);
// The summary's line for people: "pace     step lag p50 .., p99 .., max .. ms
// (a step is .. ms): kept up" (or "fell behind"), with a newline.
std::string pace_line(const ScheduleLagSummary& lag);

class ScheduleLag {
 public:
  ScheduleLag(std::size_t agents, double step_wall_s);

  // Agent i reported `step` at `now_s` (wall seconds since the schedule's start).
  void report(std::size_t agent, std::uint64_t step, double now_s);
  // Agent i is gone for good: the steps no longer wait for it.
  void lose(std::size_t agent);

  // The lag of the newest step done, if any.
  std::optional<double> latest_s() const { return latest_; }
  ScheduleLagSummary summary() const;

 private:
  void close_steps_through(std::uint64_t step, double now_s);

  double step_wall_s_;
  std::vector<std::optional<std::uint64_t>> reported_;  // per agent: newest step reported
  std::vector<bool> lost_;
  std::optional<std::uint64_t> done_through_;
  std::vector<double> lags_;
  std::optional<double> latest_;
};

}  // namespace covernet::core
