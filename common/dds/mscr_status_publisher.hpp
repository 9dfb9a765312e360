#pragma once
// The ground station's MSCR on `covernet/mscr_status` (latest value, so a
// monitor that joins late sees the current coverage at once).

#include "core/mscr/mscr_timeline.hpp"
#include "core/step/agent.hpp"
#include "dds/state_writer.hpp"

namespace covernet::msg {
class MscrStatus;
}

namespace covernet::dds {

class MscrStatusPublisher {
 public:
  explicit MscrStatusPublisher(const Participant& participant);
  void publish(const core::MscrRow& row, const core::AgentCounters& counters);

 private:
  StateWriter<msg::MscrStatus> writer_;
};

}  // namespace covernet::dds
