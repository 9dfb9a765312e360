#pragma once
// An agent host's envelope writer with the application-level transport model
// in front (core/lockstep/transport_delay.hpp): an envelope to a peer whose link
// has packet_loss or a bandwidth cap is held back for its modelled delay and
// published once that has passed, in sending order per link (one reliable
// writer delivers in order: a repaired sample holds back the ones after it).
// The host calls flush() whenever it polls, and bounds its waits by wait_bound().

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/lockstep/transport_delay.hpp"
#include "covernet.h"
#include "dds/envelope_writers.hpp"

namespace covernet::dds {

class ImpairedOutbox {
 public:
  using Clock = std::chrono::steady_clock;
  // The impairment of the link to a recipient (none: sent at once).
  using ImpairmentOf = std::function<core::TransportImpairment(const std::string& to)>;

  explicit ImpairedOutbox(EnvelopeWriters& writers) : writers_(writers) {}
  // Without this, every envelope is published at once.
  void impair(ImpairmentOf impairment_of, std::uint64_t seed);

  // Decides when `e` (of `bytes` on the wire) goes out; true if it is held back.
  bool plan(const msg::Envelope& e, std::size_t bytes);
  // Publishes what plan() decided to send now, then whatever is due.
  void send_planned();
  void flush();
  // `cap`, or less if a held envelope falls due sooner.
  std::chrono::nanoseconds wait_bound(std::chrono::nanoseconds cap) const;
  std::uint64_t delayed() const { return delayed_; }

 private:
  EnvelopeWriters& writers_;
  ImpairmentOf impairment_of_;
  std::optional<core::TransportDelayModel> model_;
  const Clock::time_point start_ = Clock::now();
  std::multimap<Clock::time_point, msg::Envelope> held_;
  std::map<std::string, Clock::time_point> link_last_due_;
  std::vector<msg::Envelope> now_;
  std::uint64_t delayed_ = 0;
};

}  // namespace covernet::dds
