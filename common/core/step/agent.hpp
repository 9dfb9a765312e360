#pragma once
// The one interface every agent's behaviour implements: a step function from
// (step, inbox) to (outbox, when to wake next). `covernet sim` drives agents
// with in-memory queues, the processes drive the same classes over DDS.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/step/messages.hpp"
#include "core/step/rejection.hpp"

namespace covernet::core {

inline constexpr std::uint64_t kNoEvent = std::numeric_limits<std::uint64_t>::max();

struct StepInput {
  std::uint64_t step = 0;
  double time = 0.0;            // step * dt
  std::vector<Envelope> inbox;  // sorted by inbox_order
};

// Running totals an agent reports with every step (progress display, summaries).
struct AgentCounters {
  std::uint64_t generated = 0;  // reports this agent created
  std::uint64_t held = 0;       // bundles in its store now
  std::uint64_t peak_held = 0;
  std::uint64_t transmissions = 0;  // bundle transmissions, first tries and retries
  std::uint64_t retransmissions = 0;
  std::uint64_t lost_transmissions = 0;  // dropped by the emulated link
  std::uint64_t duplicates_dropped = 0;
  std::uint64_t expired = 0;    // bundles dropped at the end of their lifetime
  std::uint64_t delivered = 0;  // ground station: unique reports accepted
  std::uint64_t rejected = 0;   // every rejected envelope or bundle: total(rejections)
  Rejections rejections;        // the same, per reason (core/step/rejection.hpp)
  // Process hosts only: envelopes the application-level transport model held
  // back (links' packet_loss / bandwidth without --netns); 0 in `covernet sim`.
  std::uint64_t transport_delayed = 0;
  friend bool operator==(const AgentCounters&, const AgentCounters&) = default;
};

struct StepOutput {
  std::vector<Envelope> outbox;
  // Earliest later step at which the agent may act without new input; the
  // clock skips idle stretches up to the minimum over all agents.
  std::uint64_t next_event_step = kNoEvent;
  bool finished = false;  // plan done and nothing left to forward
  AgentCounters counters;
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual const std::string& id() const = 0;
  virtual StepOutput step(const StepInput& input) = 0;
  // The last step this agent completed before a restart, when it resumed
  // from its saved state; a host must not run that step (or an earlier) again.
  virtual std::optional<std::uint64_t> resumed_after() const = 0;
};

}  // namespace covernet::core
