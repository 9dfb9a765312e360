#pragma once
// Decides the next step of a lockstep mission from every agent's report of
// the current one (SPEC §3): the next step when anything was sent (it must be
// consumed there), otherwise a jump to the earliest step any agent may act at,
// and the end when all agents are finished and nothing is in flight.

#include <cstdint>
#include <optional>

namespace covernet::core {

class LockstepScheduler {
 public:
  // limit_step: the last step of the mission (time.limit / dt).
  // skip_idle = false runs every step (the reference for the skip's exactness).
  LockstepScheduler(std::uint64_t limit_step, bool skip_idle)
      : limit_step_(limit_step), skip_idle_(skip_idle) {}

  void begin_step(std::uint64_t step);
  void report(std::uint64_t next_event_step, bool finished, std::uint64_t sent);
  // The step to run next, or nullopt when the mission is over.
  std::optional<std::uint64_t> next_step() const;
  // Why next_step() returned nullopt.
  bool reached_limit() const { return reached_limit_; }

 private:
  std::uint64_t limit_step_;
  bool skip_idle_;
  std::uint64_t step_ = 0;
  std::uint64_t earliest_event_ = 0;
  std::uint64_t sent_ = 0;
  bool all_finished_ = true;
  mutable bool reached_limit_ = false;
};

}  // namespace covernet::core
