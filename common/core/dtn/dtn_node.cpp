#include "core/dtn/dtn_node.hpp"

#include <algorithm>

namespace covernet::core {

namespace {
std::uint64_t bundle_key(const BundleId& id) { return mix64(stable_hash(id.origin) ^ mix64(id.seq)); }

std::uint64_t ack_key(const std::vector<BundleId>& ids) {
  std::uint64_t h = 0x5ca1ab1eull;
  for (const BundleId& id : ids) h = mix64(h ^ bundle_key(id));
  return h;
}
}  // namespace

DtnNode::DtnNode(BundleStore& store, const ContactModel& contacts, std::uint64_t ack_timeout_steps)
    : store_(store), contacts_(contacts), ack_timeout_steps_(std::max<std::uint64_t>(1, ack_timeout_steps)) {
  for (Bundle& b : store_.held()) held_.emplace(b.id, std::move(b));
}

void DtnNode::begin_step(double now) {
  batch_.emplace(store_);
  for (const Bundle& b : store_.expire(now)) {
    held_.erase(b.id);
    in_flight_.erase(b.id);
    ++expired_;
  }
}

void DtnNode::originate(const Bundle& bundle) {
  if (store_.put(bundle)) {
    held_.emplace(bundle.id, bundle);
  }
}

std::optional<Bundle> DtnNode::receive(const Envelope& envelope) {
  if (const auto* transfer = std::get_if<BundleTransfer>(&envelope.payload)) {
    const Bundle& b = transfer->bundle;
    // Ack duplicates too: the sender evidently missed our earlier ack.
    acks_owed_[envelope.from].push_back(b.id);
    if (!store_.put(b)) {
      ++duplicates_;
      return std::nullopt;
    }
    held_.emplace(b.id, b);
    return b;
  }
  if (const auto* ack = std::get_if<CustodyAck>(&envelope.payload)) {
    for (const BundleId& id : ack->ids) {
      if (held_.erase(id) != 0) store_.release(id);
      in_flight_.erase(id);
    }
  }
  return std::nullopt;
}

void DtnNode::send_acks(Outbox& out, std::uint64_t step, double t, const LinkLookup& link_to) {
  for (auto& [peer, ids] : acks_owed_) {
    // A down link drops the ack; the peer retransmits and is acked again then.
    const std::optional<LinkSpec> link = link_to(peer);
    if (!link) continue;
    if (contacts_.lost(*link, out.self(), peer, ack_key(ids), step)) continue;
    out.send(peer, t, CustodyAck{std::move(ids)});
  }
  acks_owed_.clear();
}

void DtnNode::forward(Outbox& out, const std::string& next_hop, const LinkSpec& link,
                      std::uint64_t step, double t) {
  for (const auto& [id, bundle] : held_) {
    auto flight = in_flight_.find(id);
    if (flight != in_flight_.end()) {
      if (step < flight->second + ack_timeout_steps_) continue;
      ++retransmissions_;
    }
    ++transmissions_;
    in_flight_[id] = step;
    if (contacts_.lost(link, out.self(), next_hop, bundle_key(id), step)) {
      ++lost_;
      continue;
    }
    out.send(next_hop, t, BundleTransfer{bundle});
  }
}

void DtnNode::consume(const BundleId& id) {
  if (held_.erase(id) != 0) store_.release(id);
  in_flight_.erase(id);
}

bool DtnNode::has_due(std::uint64_t step) const {
  if (held_.size() > in_flight_.size()) return true;
  return std::any_of(in_flight_.begin(), in_flight_.end(),
                     [&](const auto& f) { return step >= f.second + ack_timeout_steps_; });
}

std::uint64_t DtnNode::next_forwarding_step(const LinkSpec& link, double dt, std::uint64_t step,
                                            std::uint64_t scan_steps) const {
  std::uint64_t next = kNoEvent;
  if (const std::uint64_t timeout = next_timeout_step(); timeout > step + 1) next = timeout;
  if (has_due(step + 1)) {
    next = std::min(next, ContactModel::first_step_up(link, dt, step + 1, step + scan_steps));
  }
  return next;
}

std::uint64_t DtnNode::next_timeout_step() const {
  std::uint64_t next = kNoEvent;
  for (const auto& [id, sent] : in_flight_) next = std::min(next, sent + ack_timeout_steps_);
  return next;
}

void DtnNode::add_counters(AgentCounters& c) const {
  c.held = held_.size();
  c.peak_held = store_.stats().peak_held;
  c.transmissions = transmissions_;
  c.retransmissions = retransmissions_;
  c.lost_transmissions = lost_;
  c.duplicates_dropped = duplicates_;
  c.expired = expired_;
}

}  // namespace covernet::core
