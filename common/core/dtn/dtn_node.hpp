#pragma once
// One hop's delay-tolerant store-and-forward logic, shared by every agent that
// carries bundles: custody of received bundles (with duplicate suppression and
// a custody acknowledgement to the previous hop) and forwarding of held
// bundles to the next hop, retransmitting while unacknowledged.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/dtn/ack_timeout.hpp"
#include "core/dtn/bundle_store.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/retransmission_timer.hpp"
#include "core/step/agent.hpp"
#include "core/step/outbox.hpp"

namespace covernet::core {

class DtnNode {
 public:
  // ack_timeout: when a transmission not acknowledged goes again; a custody
  // ack takes at least two steps to come back (one there, one back).
  DtnNode(BundleStore& store, const ContactModel& contacts, AckTimeout ack_timeout);

  // Takes custody of a bundle this agent made (a new sensing report).
  void originate(const Bundle& bundle);

  // What a hop checks of a bundle handed to it before taking custody: the
  // reason to reject it (core/step/rejection.hpp), or nullopt to accept.
  using BundleCheck = std::function<std::optional<std::string>(const Envelope&, const Bundle&, double now)>;
  void set_bundle_check(BundleCheck check) { check_ = std::move(check); }

  // Processes a BundleTransfer or CustodyAck; other payloads are ignored.
  // Returns the bundle if it was new to this hop. A bundle the check rejects
  // is counted and gets no custody ack; an ack is taken only for bundles in
  // flight to its sender (anything else of it is counted as forged_ack).
  std::optional<Bundle> receive(const Envelope& envelope);
  // Counts a rejection the agent itself decided (saved with the hop's state).
  void reject(const std::string& reason) { ++rejections_[reason]; }
  const Rejections& rejections() const { return rejections_; }

  // Sends the acks owed for this step's receipts to each previous hop whose
  // link is up; `link_to` gives that link, or nullopt when it is down now.
  using LinkLookup = std::function<std::optional<LinkSpec>(const std::string& peer)>;
  void send_acks(Outbox& out, std::uint64_t step, double t, const LinkLookup& link_to);

  // Transmits every held bundle not awaiting an ack over an up link.
  void forward(Outbox& out, const std::string& next_hop, const LinkSpec& link, std::uint64_t step, double t);

  // Releases a bundle without forwarding (the ground station consumes them).
  void consume(const BundleId& id);

  bool has_due(std::uint64_t step) const;
  // Earliest step at which an unacknowledged transmission becomes due again.
  std::uint64_t next_timeout_step() const;
  // The next step at which forwarding over a range-less link (only outage
  // windows can hold it down) may do something: a retransmission timer, or
  // the link coming up for bundles that are due. kNoEvent if neither.
  std::uint64_t next_forwarding_step(const LinkSpec& link, double dt, std::uint64_t step,
                                     std::uint64_t scan_steps) const;
  std::size_t held() const { return held_.size(); }
  const std::map<BundleId, Bundle>& held_bundles() const { return held_; }
  void add_counters(AgentCounters& c) const;
  // Each next hop's measured round trip (measured ack timeouts only).
  const std::map<std::string, RttEstimator>& round_trips() const { return timer_.links(); }

  // The agent's saved state (a JSON object), stored in this step's
  // transaction with the bundles and with this node's own state: the
  // retransmission timers and the counters, so that a restarted hop
  // retransmits and counts exactly as if it had never stopped.
  void save_agent_state(const std::string& state);
  // What the agent saved last, as it gave it; nullopt on a fresh store.
  std::optional<std::string> agent_state() const { return agent_state_; }

  // Groups the step's store writes into one durable transaction, and drops
  // bundles whose lifetime ended by `now` (counted, never forwarded again);
  // acks received until the next call arrived at `step`.
  void begin_step(std::uint64_t step, double now);
  void end_step() {
    batch_->commit();
    batch_.reset();
  }

 private:
  void restore_state();
  void take_ack(const Envelope& envelope, const CustodyAck& ack);

  BundleStore& store_;
  std::optional<BundleStore::Batch> batch_;
  const ContactModel& contacts_;
  std::map<BundleId, Bundle> held_;  // mirror of the store, ordered by id
  RetransmissionTimer timer_;        // the held bundles awaiting an ack
  std::uint64_t step_ = 0;           // the step being run
  double now_ = 0.0;                 // its time
  BundleCheck check_;
  Rejections rejections_;
  std::map<std::string, std::vector<BundleId>> acks_owed_;
  std::uint64_t transmissions_ = 0;
  std::uint64_t retransmissions_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t duplicates_ = 0;
  std::uint64_t expired_ = 0;
  std::uint64_t peak_before_ = 0;  // peak held before the last restart
  std::optional<std::string> agent_state_;
};

}  // namespace covernet::core
