#pragma once
// How often reliable covernet writers heartbeat. Every writer with an
// unacknowledged sample heartbeats all its matched readers each period and
// every reader answers at once: 10 ms repairs a lost sample quickly and costs
// nothing over shared memory, but a bandwidth-capped real link needs a longer
// period (the launcher sets kHeartbeatEnv for such `--netns` runs). No Fast
// DDS types here, so the launcher can use it.

#include <chrono>
#include <cstdint>

namespace covernet::dds {

inline constexpr std::uint32_t kDefaultHeartbeatMs = 10;
/// Environment variable overriding the period, in milliseconds [1, 10000].
inline constexpr const char* kHeartbeatEnv = "COVERNET_HEARTBEAT_MS";

/// $COVERNET_HEARTBEAT_MS if set, else kDefaultHeartbeatMs. Throws ConfigError
/// naming the value if it is not an integer in [1, 10000].
std::chrono::milliseconds heartbeat_period();

}  // namespace covernet::dds
