#pragma once
// What a real-time clock learns from the step-done reports it takes while it
// keeps to its wall-clock schedule: whether the mission is over
// (RealtimeCompletion), how far the steps lag behind the schedule
// (ScheduleLag), and when to warn that the processes do not keep up.

#include <cstdint>
#include <optional>
#include <string>

#include "core/lockstep/realtime_completion.hpp"
#include "core/lockstep/schedule_lag.hpp"

namespace covernet::core {

class RealtimePace {
 public:
  // step_wall_s: wall time of one step (dt / rate).
  RealtimePace(std::size_t agents, double step_wall_s);

  // Agent i's report of `step`, taken at `now_s` wall seconds after the start.
  void report(std::size_t agent, std::uint64_t step, bool finished, double now_s);
  void lose(std::size_t agent);

  bool complete() const { return completion_.complete(); }
  std::optional<double> latest_lag_s() const { return lag_.latest_s(); }
  ScheduleLagSummary lag_summary() const { return lag_.summary(); }

  // A warning when the newest step done lags a step or more behind its
  // schedule, at most one per kWarnEveryS; nullopt otherwise.
  std::optional<std::string> falling_behind(double now_s);
  static constexpr double kWarnEveryS = 5.0;

 private:
  double step_wall_s_;
  RealtimeCompletion completion_;
  ScheduleLag lag_;
  std::optional<double> warned_at_;
};

}  // namespace covernet::core
