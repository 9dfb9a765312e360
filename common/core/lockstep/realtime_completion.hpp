#pragma once
// Decides when a real-time mission is over, by LockstepScheduler's rule
// (every agent finished, nothing in flight) adapted to a clock that never
// waits: reports arrive late and agents skip steps, so each agent's latest
// report alone proves nothing. A hop holds every bundle in its custody until
// the next hop acknowledges it, in a later step than the one it was received
// in, so the custody spans of a bundle cover every step from its creation to
// its consumption; if all agents reported finished for every step from some
// step s on, and all have reported s or later, nothing is held anywhere at s
// and no sensing remains: every report was delivered or expired.

#include <cstdint>
#include <optional>
#include <vector>

namespace covernet::core {

class RealtimeCompletion {
 public:
  explicit RealtimeCompletion(std::size_t agents);

  // Agent i's report of `step`. A report of a step not newer than its latest
  // (a restarted process re-reporting its last step) changes nothing.
  void report(std::size_t agent, std::uint64_t step, bool finished);
  // Agent i is gone for good and counts as finished (a camera lost for good).
  void lose(std::size_t agent);

  // Whether a step exists that every agent reported past, finished since.
  bool complete() const;

 private:
  struct AgentState {
    std::optional<std::uint64_t> latest;          // newest step reported
    std::optional<std::uint64_t> finished_since;  // first step of its current finished run
    bool lost = false;
  };
  std::vector<AgentState> agents_;
};

}  // namespace covernet::core
