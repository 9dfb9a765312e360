#include "netns/link_heartbeat.hpp"

#include <algorithm>

namespace covernet::cli {

std::uint32_t heartbeat_ms_for_links(const std::vector<HostLink>& links, std::uint32_t default_ms) {
  std::uint64_t ms = default_ms;
  for (const HostLink& l : links) {
    if (l.spec.bandwidth <= 0.0) continue;
    // period >= round trip / (cap / 4), rounded up to whole milliseconds.
    const double needed = 4.0 * 1000.0 * static_cast<double>(kHeartbeatRoundTripBytes) / l.spec.bandwidth;
    ms = std::max<std::uint64_t>(ms, static_cast<std::uint64_t>(needed + 0.999));
  }
  return static_cast<std::uint32_t>(ms);
}

}  // namespace covernet::cli
