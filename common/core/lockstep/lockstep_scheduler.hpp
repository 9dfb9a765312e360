#pragma once
// Decides, from every agent's report of a step, which step runs next and who
// takes part in it (docs/model.md#time). Anything sent must be consumed at the very next
// step; otherwise time jumps to the earliest step at which some agent said it
// may act. Only agents with mail or a due event run a step: every other agent
// has promised (by its next-event step) that stepping it would change nothing.
// The mission ends when all agents are finished and nothing is in flight.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace covernet::core {

class LockstepScheduler {
 public:
  // limit_step: the last step of the mission (time.limit / dt). skip_idle =
  // false runs every agent at every step: the reference for the skip's exactness.
  LockstepScheduler(std::size_t agents, std::uint64_t limit_step, bool skip_idle);

  // Whether agent i runs at `step` (call after next_step() chose it).
  bool active(std::size_t agent, std::uint64_t step) const;
  void report(std::size_t agent, std::uint64_t next_event_step, bool finished);
  // `count` envelopes were sent to agent i in the current step.
  void deliver(std::size_t agent, std::uint64_t count);
  // Envelopes agent i must hold at the next step (those sent to it now).
  std::uint64_t inbox(std::size_t agent) const { return state_[agent].inbox; }

  // Agent i died for good (a camera whose process was lost): it never runs
  // again, counts as finished, and what is sent to it is dropped.
  void lose(std::size_t agent);
  bool lost(std::size_t agent) const { return state_[agent].lost; }
  // Agent i takes part in the current step after all (it was just handed an
  // envelope that did not come from an agent's step: a loss notice).
  void wake(std::size_t agent) { state_[agent].woken = true; }

  // Closes the current step: the step to run next, or nullopt when the mission is over.
  std::optional<std::uint64_t> next_step();
  bool reached_limit() const { return reached_limit_; }

 private:
  struct AgentState {
    std::uint64_t next_event = 0;
    bool finished = false;
    std::uint64_t inbox = 0;    // for the step being decided
    std::uint64_t pending = 0;  // collected during the current step
    bool lost = false;
    bool woken = false;  // for the current step only
  };
  std::vector<AgentState> state_;
  std::uint64_t limit_step_;
  bool skip_idle_;
  std::uint64_t step_ = 0;
  bool first_ = true;
  bool reached_limit_ = false;
};

}  // namespace covernet::core
