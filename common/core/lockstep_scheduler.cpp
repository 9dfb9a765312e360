#include "core/lockstep_scheduler.hpp"

#include <algorithm>

#include "core/agent.hpp"

namespace covernet::core {

void LockstepScheduler::begin_step(std::uint64_t step) {
  step_ = step;
  earliest_event_ = kNoEvent;
  sent_ = 0;
  all_finished_ = true;
}

void LockstepScheduler::report(std::uint64_t next_event_step, bool finished, std::uint64_t sent) {
  earliest_event_ = std::min(earliest_event_, next_event_step);
  all_finished_ = all_finished_ && finished;
  sent_ += sent;
}

std::optional<std::uint64_t> LockstepScheduler::next_step() const {
  if (sent_ == 0 && all_finished_) return std::nullopt;
  std::uint64_t next = step_ + 1;
  if (skip_idle_ && sent_ == 0) next = std::max(next, earliest_event_);
  // An agent with nothing left to wait for reports kNoEvent; a finished-looking
  // mission that still holds data then runs into the limit, never forever.
  if (next > limit_step_) {
    reached_limit_ = true;
    return std::nullopt;
  }
  return next;
}

}  // namespace covernet::core
