#pragma once
// How every store-and-forward agent ends a step: the step's store writes
// commit before anything it sends leaves (an acked bundle is always on disk),
// then its envelopes and its node's counters go out. The agent adds when it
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

}  // namespace covernet::core
