#pragma once
// What agents send each other in one step. The same envelopes travel through
// in-memory queues (`covernet sim`) and DDS topics (`covernet run`).

#include <cstdint>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "core/geometry/motion_segment.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

// Where an agent is and will be until `motion.t_end` unless it says otherwise.
struct Telemetry {
  std::string role;
  MotionSegment motion;
  std::string activity;
  friend bool operator==(const Telemetry&, const Telemetry&) = default;
};

// A bundle crossing one hop (the envelope names the hop).
struct BundleTransfer {
  Bundle bundle;
  friend bool operator==(const BundleTransfer&, const BundleTransfer&) = default;
};

// The envelope's sender took custody of these bundles from the recipient.
struct CustodyAck {
  std::vector<BundleId> ids;
  friend bool operator==(const CustodyAck&, const CustodyAck&) = default;
};

// Ground station -> scatter drone: drop sensor number `sensor` (0-based, in
// command order) at candidate `target_index`, position `target`.
struct ScatterCommand {
  std::uint64_t sensor = 0;
  std::uint64_t target_index = 0;
  Vec3 target;
  friend bool operator==(const ScatterCommand&, const ScatterCommand&) = default;
};

// Scatter drone -> ground station: where that sensor actually landed.
struct DropReport {
  std::uint64_t sensor = 0;
  std::uint64_t target_index = 0;
  Vec3 target;
  Vec3 landed;
  friend bool operator==(const DropReport&, const DropReport&) = default;
};

// Clock -> every live agent: `agent` died (its DDS liveliness was lost, or the
// fault schedule killed it in `covernet sim`) and takes no further part.
struct AgentLost {
  std::string agent;
  friend bool operator==(const AgentLost&, const AgentLost&) = default;
};

// The sender id of what the clock itself sends (AgentLost).
inline const std::string kClockSender = "clock";

using Payload = std::variant<Telemetry, BundleTransfer, CustodyAck, ScatterCommand, DropReport, AgentLost>;

struct Envelope {
  std::string from;
  std::string to;
  std::uint64_t seq = 0;  // per sender, increasing: with `from`, a total order
  double sent_at = 0.0;
  Payload payload;
  friend bool operator==(const Envelope&, const Envelope&) = default;
};

// Receivers process a step's inbox in this order, whatever order it arrived in.
inline bool inbox_order(const Envelope& a, const Envelope& b) {
  return std::tie(a.from, a.seq) < std::tie(b.from, b.seq);
}

}  // namespace covernet::core
