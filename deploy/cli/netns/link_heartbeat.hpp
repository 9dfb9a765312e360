#pragma once
// The DDS writer heartbeat a `covernet run --netns` mission can afford on its
// real links. Every reliable writer with an unacknowledged sample heartbeats
// all its matched readers each period, and every reader answers at once, so
// on a bandwidth-capped link that control traffic alone can exceed the cap:
// the policer then drops heartbeats, acknowledgements and data alike, the
// writers stay unacknowledged, and the heartbeats go on (measured: a 20 kB/s
// link carried 18,785 heartbeats and 16,315 acknowledgements but 185 data
// messages in a 157 s run). Pure: no DDS.

#include <cstdint>
#include <vector>

#include "netns/packet_loss_rules.hpp"

namespace covernet::cli {

// About the bytes on the wire of one heartbeat plus the acknowledgement it
// draws (IP + UDP + RTPS headers and submessages, measured ~96 + ~90 bytes).
inline constexpr std::uint64_t kHeartbeatRoundTripBytes = 200;

// The heartbeat period, in milliseconds, that keeps one writer's heartbeats
// and their answers within a quarter of the smallest bandwidth cap of
// `links`, and never below `default_ms` (the localhost default). Links
// without a cap do not constrain it.
std::uint32_t heartbeat_ms_for_links(const std::vector<HostLink>& links, std::uint32_t default_ms);

}  // namespace covernet::cli
