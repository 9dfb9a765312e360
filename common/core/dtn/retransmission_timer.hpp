#pragma once
// The bundles a hop has sent and awaits custody acks for, and when each is due
// to go again: after AckTimeout's fixed steps, or, measured, after its link's
// RTO (RttEstimator) doubled for every time the bundle already went unacked
// (RFC 6298's back-off, per bundle). A measured link whose peer has not
// answered since a bundle went is silent (the peer is down, or everything is
// lost): it gets one probe per backed-off RTO, as TCP's single timer per
// connection, not every bundle again. Fixed timers keep today's exact timing,
// so `covernet sim` and lockstep runs are unchanged.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/dtn/ack_timeout.hpp"
#include "core/dtn/rtt_estimator.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

class RetransmissionTimer {
 public:
  explicit RetransmissionTimer(AckTimeout timeout);

  // Records a transmission of `id` to `peer` at `step`; true if the bundle
  // was in flight already (a retransmission; to a silent link, its probe).
  bool transmit(const BundleId& id, const std::string& peer, std::uint64_t step);
  // The next hop took custody of `id`, as learnt at `step`: its link answers.
  void acknowledge(const BundleId& id, std::uint64_t step);
  // Stops timing `id` without a sample (expired, consumed).
  void forget(const BundleId& id);

  bool in_flight(const BundleId& id) const { return flights_.count(id) != 0; }
  // Whether `id` is in flight to `peer`, the one hop that may ack it. A flight
  // restored from a fixed timer's state names no peer (that form predates
  // the check) and is taken as sent to whoever acks it.
  bool in_flight_to(const BundleId& id, const std::string& peer) const;
  std::size_t size() const { return flights_.size(); }
  // Whether a bundle in flight may go again at `step`: its timeout passed and
  // its peer answered since it went, or the silent link's probe gate is open.
  bool due(const BundleId& id, std::uint64_t step) const;
  bool any_due(std::uint64_t step) const;
  // The earliest step at which some bundle in flight falls due; kNoEvent if none.
  std::uint64_t next_due_step() const;
  // The timeout a first transmission to `peer` would get now, in steps.
  std::uint64_t timeout_steps(const std::string& peer) const;
  const std::map<std::string, RttEstimator>& links() const { return links_; }

  // The saved form, inside the hop's state: fixed timers save exactly what
  // they always did ([origin, seq, step] per bundle), measured ones add the
  // attempts, the peer, each link's estimate and its silence.
  nlohmann::json save_flights() const;
  nlohmann::json save_links() const;
  nlohmann::json save_silence() const;
  bool any_silence() const { return !silence_.empty(); }
  void restore(const nlohmann::json& flights, const nlohmann::json* links,
               const nlohmann::json* silence = nullptr);

 private:
  struct Flight {
    std::uint64_t sent = 0;      // step of the last transmission
    std::uint64_t attempts = 0;  // transmissions so far
    std::string peer;
  };
  // Since when a next hop is known to answer, and while it is silent when
  // its next probe may go (RFC 6298 5.4-5.5, per link).
  struct Silence {
    std::optional<std::uint64_t> answered;  // step of its newest ack
    std::uint64_t gate = 0;                 // no probe before this step
    std::uint64_t probes = 0;               // probes since it last answered
  };
  std::uint64_t deadline(const Flight& f) const;
  // The deadline, held back to the probe gate while the flight's link is silent.
  std::uint64_t due_step(const Flight& f) const;
  bool answered_since(const Flight& f) const;
  RttEstimator& link(const std::string& peer);

  AckTimeout timeout_;
  std::map<BundleId, Flight> flights_;
  std::map<std::string, RttEstimator> links_;  // measured timers only
  std::map<std::string, Silence> silence_;     // measured timers only
};

}  // namespace covernet::core
