#pragma once
// An agent's counters as JSON, the keys every mission writes alike (summary.json
// and the dashboard's counters); each adds the counters only it reports.

#include <nlohmann/json.hpp>

#include "core/step/agent.hpp"

namespace covernet::core {

// generated, held, peak_held, transmissions, retransmissions,
// lost_transmissions, duplicates_dropped, delivered, rejected.
inline nlohmann::json transfer_counters_json(const AgentCounters& c) {
  return {{"generated", c.generated},
          {"held", c.held},
          {"peak_held", c.peak_held},
          {"transmissions", c.transmissions},
          {"retransmissions", c.retransmissions},
          {"lost_transmissions", c.lost_transmissions},
          {"duplicates_dropped", c.duplicates_dropped},
          {"delivered", c.delivered},
          {"rejected", c.rejected}};
}

}  // namespace covernet::core
