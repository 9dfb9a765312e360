#pragma once
// Makes an agent's death part of the lockstep timeline: before a step, the
// clock (DDS liveliness told it) or `covernet sim` (the fault schedule told
// it) marks the agent lost in the scheduler and hands every live agent an
// AgentLost envelope from kClockSender to read in that very step. Both use
// this class, so both number and address the notices alike.

#include <cstdint>
#include <string>
#include <vector>

#include "core/lockstep/lockstep_scheduler.hpp"
#include "core/step/messages.hpp"

namespace covernet::core {

class LossAnnouncer {
 public:
  // `agents` in the scheduler's order. Returns the notices (none if `lost` is
  // unknown or already lost), and wakes their recipients for the current step.
  std::vector<Envelope> announce(LockstepScheduler& scheduler, const std::vector<std::string>& agents,
                                 const std::string& lost, double t);

 private:
  std::uint64_t next_seq_ = 0;
};

}  // namespace covernet::core
