#include "core/lockstep/realtime_pace.hpp"

#include <cstdio>

namespace covernet::core {

RealtimePace::RealtimePace(std::size_t agents, double step_wall_s)
    : step_wall_s_(step_wall_s), completion_(agents), lag_(agents, step_wall_s) {}

void RealtimePace::report(std::size_t agent, std::uint64_t step, bool finished, double now_s) {
  completion_.report(agent, step, finished);
  lag_.report(agent, step, now_s);
}

void RealtimePace::lose(std::size_t agent) {
  completion_.lose(agent);
  lag_.lose(agent);
}

std::optional<std::string> RealtimePace::falling_behind(double now_s) {
  const std::optional<double> lag = lag_.latest_s();
  if (!lag || *lag < step_wall_s_) return std::nullopt;
  if (warned_at_ && now_s - *warned_at_ < kWarnEveryS) return std::nullopt;
  warned_at_ = now_s;
  char text[200];
  std::snprintf(text, sizeof text,
                "real time: steps are done %.0f ms (%.1f steps) behind their schedule; the processes do not "
                "keep up with this rate (a lower --rate does)",
                *lag * 1e3, *lag / step_wall_s_);
  return std::string(text);
}

}  // namespace covernet::core
