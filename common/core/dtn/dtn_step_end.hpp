#pragma once
// How every store-and-forward agent ends a step: the step's store writes
// commit before anything it sends leaves (an acked bundle is always on disk),
// then its envelopes (at most one step's bound) and its node's counters go out. The agent adds when it
// acts next, whether it is finished and its own counters.

#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/outbox.hpp"

namespace covernet::core {

inline StepOutput end_dtn_step(DtnNode& dtn, Outbox& outbox) {
  dtn.end_step();
  StepOutput out;
  out.outbox = outbox.take();
  dtn.add_counters(out.counters);
  return out;
}

// Envelopes beyond one step's bound go out next step: the agent runs then and
// is not finished before they have left. Call after setting next_event_step.
inline void wake_for_waiting(const Outbox& outbox, std::uint64_t step, StepOutput& out) {
  if (outbox.waiting() == 0) return;
  out.next_event_step = step + 1;
  out.finished = false;
}

}  // namespace covernet::core
