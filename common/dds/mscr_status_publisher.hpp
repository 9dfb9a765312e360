#pragma once
// The ground station's MSCR on `covernet/mscr_status` (latest value, so a
// monitor that joins late sees the current coverage at once).

#include <memory>

#include "core/agents/agent.hpp"
#include "core/mscr/mscr_timeline.hpp"

namespace covernet::dds {

class Participant;

class MscrStatusPublisher {
 public:
  explicit MscrStatusPublisher(const Participant& participant);
  ~MscrStatusPublisher();
  void publish(const core::MscrRow& row, const core::AgentCounters& counters);

 private:
  struct Writer;
  std::unique_ptr<Writer> writer_;
};

}  // namespace covernet::dds
