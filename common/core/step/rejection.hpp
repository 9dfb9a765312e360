#pragma once
// Why an agent turned an envelope or a bundle away, and the bounds a sender
// cannot plausibly exceed (docs/security.md#validation-without-dds-security).
// Every rejection is counted per reason, so a forged input is visible in
// summary.json and on the dashboard instead of silently changing a mission.

#include <cstdint>
#include <map>
#include <string>

namespace covernet::core {

// Reason -> how many times; ordered, so summaries list reasons alike everywhere.
using Rejections = std::map<std::string, std::uint64_t>;

namespace rejection {
// A custody ack from a hop this agent never sent those bundles to.
inline const std::string kForgedAck = "forged_ack";
// The sender is no scenario agent, or not one that may send this to us.
inline const std::string kUnknownSender = "unknown_sender";
// A payload (or a bundle's content) of another mission kind.
inline const std::string kWrongKind = "wrong_kind";
// An envelope or bundle sequence number no agent can have reached by now.
inline const std::string kImplausibleSeq = "implausible_seq";
// A report whose position or time is not what its SN's plan makes there.
inline const std::string kOffPlan = "off_plan";
// A report outside the area, or of an origin that is no source.
inline const std::string kMalformed = "malformed";
// A report again under an accepted (origin, seq) but with other content:
// the first is kept (acked as a duplicate), the conflict counted.
inline const std::string kConflict = "conflict";
// A clock tick or step report whose MAC under the run's clock key fails
// (dds/clock_message_auth.hpp): no clock and no agent made it.
inline const std::string kForgedTick = "forged_tick";
// The claimed sender (an envelope's from, a step report's source, the clock
// of a tick) is not the participant that wrote the sample: dropped by the
// DDS host before the agent sees it (docs/security.md, "Threat model").
inline const std::string kImpostor = "impostor";
// Lockstep: an envelope under a (sender, seq) of a step that the clock did
// not vouch for, or with another digest than the one it vouched for
// (dds/envelope_inbox.hpp): a forgery that took a real sender's name and seq.
inline const std::string kUnvouchedEnvelope = "unvouched_envelope";
}  // namespace rejection

// No agent sends 2^48 envelopes in a mission (that is ~10^14, over 10^6 per
// step for 10^8 steps): a larger envelope seq is forged.
inline constexpr std::uint64_t kMaxPlausibleEnvelopeSeq = std::uint64_t{1} << 48;

inline std::uint64_t total(const Rejections& r) {
  std::uint64_t n = 0;
  for (const auto& [reason, count] : r) n += count;
  return n;
}

}  // namespace covernet::core
