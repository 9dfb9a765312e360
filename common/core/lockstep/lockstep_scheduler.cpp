#include "core/lockstep/lockstep_scheduler.hpp"

#include <algorithm>

#include "core/step/agent.hpp"

namespace covernet::core {

LockstepScheduler::LockstepScheduler(std::size_t agents, std::uint64_t limit_step, bool skip_idle)
    : state_(agents), limit_step_(limit_step), skip_idle_(skip_idle) {}

bool LockstepScheduler::active(std::size_t agent, std::uint64_t step) const {
  const AgentState& a = state_[agent];
  if (a.lost) return false;
  if (!skip_idle_ || first_ || a.woken) return true;  // everyone runs step 0 to announce itself
  return a.inbox > 0 || a.next_event <= step;
}

void LockstepScheduler::lose(std::size_t agent) {
  AgentState& a = state_[agent];
  a = AgentState{};
  a.lost = true;
  a.finished = true;
  a.next_event = kNoEvent;
}

void LockstepScheduler::report(std::size_t agent, std::uint64_t next_event_step, bool finished) {
  state_[agent].next_event = next_event_step;
  state_[agent].finished = finished;
}

void LockstepScheduler::deliver(std::size_t agent, std::uint64_t count) {
  if (!state_[agent].lost) state_[agent].pending += count;
}

std::optional<std::uint64_t> LockstepScheduler::next_step() {
  std::uint64_t sent = 0;
  bool all_finished = true;
  std::uint64_t earliest = kNoEvent;
  for (AgentState& a : state_) {
    a.woken = false;
    a.inbox = a.pending;
    a.pending = 0;
    sent += a.inbox;
    all_finished = all_finished && a.finished;
    earliest = std::min(earliest, a.next_event);
  }
  first_ = false;
  if (sent == 0 && all_finished) return std::nullopt;
  std::uint64_t next = step_ + 1;
  if (skip_idle_ && sent == 0) next = std::max(next, earliest);
  // kNoEvent from everyone while data is still held (a link that never comes
  // back) runs into the limit instead of forever.
  if (next > limit_step_) {
    reached_limit_ = true;
    return std::nullopt;
  }
  step_ = next;
  return next;
}

}  // namespace covernet::core
