#include "core/lockstep/realtime_completion.hpp"

#include <algorithm>

namespace covernet::core {

RealtimeCompletion::RealtimeCompletion(std::size_t agents) : agents_(agents) {}

void RealtimeCompletion::report(std::size_t agent, std::uint64_t step, bool finished) {
  AgentState& a = agents_.at(agent);
  if (a.lost || (a.latest && step <= *a.latest)) return;
  a.latest = step;
  if (!finished) {
    a.finished_since.reset();
  } else if (!a.finished_since) {
    a.finished_since = step;
  }
}

void RealtimeCompletion::lose(std::size_t agent) { agents_.at(agent).lost = true; }

bool RealtimeCompletion::complete() const {
  std::uint64_t latest_common = ~std::uint64_t{0};  // the oldest of the latest reports
  std::uint64_t finished_from = 0;                  // the newest start of a finished run
  for (const AgentState& a : agents_) {
    if (a.lost) continue;
    if (!a.finished_since) return false;
    latest_common = std::min(latest_common, *a.latest);
    finished_from = std::max(finished_from, *a.finished_since);
  }
  return finished_from <= latest_common;
}

}  // namespace covernet::core
