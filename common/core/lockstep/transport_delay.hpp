#pragma once
// The application-level stand-in for a lossy, capped transport: what
// `links.<hop>.packet_loss` and `bandwidth` do to an envelope when the
// processes do not run in network namespaces (`covernet run` without
// --netns). Like DDS over a lossy link, nothing is lost: an envelope whose
// sending is "lost" is repaired one heartbeat/NACK round later, retries are
// lost again with the same probability (a geometric number of rounds), and a
// bandwidth cap queues envelopes behind each other on their link (size / rate).
// The draws are a counter-based hash of (seed, link, message, attempt), so a
// run is reproducible. Only wall time is affected: in lockstep receivers wait
// for every announced envelope, so the timeline stays that of `sim`.

#include <cstdint>
#include <map>
#include <string>

namespace covernet::core {

struct TransportImpairment {
  double packet_loss = 0.0;  // [0, 1): P(one sending attempt is lost)
  double bandwidth = 0.0;    // bytes/s, 0 = no cap
  bool any() const { return packet_loss > 0.0 || bandwidth > 0.0; }
};

struct TransportDelay {
  double seconds = 0.0;       // from the send to delivery
  std::uint32_t repairs = 0;  // lost attempts before the one that arrived
};

class TransportDelayModel {
 public:
  // repair_round_s: time to notice and resend a lost sample (a writer
  // heartbeat plus the reader's NACK; covernet's heartbeat is 10 ms).
  explicit TransportDelayModel(std::uint64_t seed, double repair_round_s = 0.010);

  // The delay of an envelope of `bytes` sent at wall time `now_s` over
  // `link` (any stable name of the directed link), identified by
  // `message_key`. Calls must come in sending order per link (the cap queues).
  TransportDelay delay(const std::string& link, const TransportImpairment& impairment,
                       std::uint64_t message_key, std::size_t bytes, double now_s);

  // Give up at this many rounds: a loss of 0.999 would otherwise take forever.
  static constexpr std::uint32_t kMaxRepairs = 64;

 private:
  std::uint64_t seed_;
  double repair_round_s_;
  std::map<std::string, double> link_free_at_;  // when the link's last queued envelope is through
};

}  // namespace covernet::core
