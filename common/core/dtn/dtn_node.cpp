#include "core/dtn/dtn_node.hpp"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace covernet::core {

namespace {
std::uint64_t bundle_key(const BundleId& id) { return mix64(stable_hash(id.origin) ^ mix64(id.seq)); }

std::uint64_t ack_key(const std::vector<BundleId>& ids) {
  std::uint64_t h = 0x5ca1ab1eull;
  for (const BundleId& id : ids) h = mix64(h ^ bundle_key(id));
  return h;
}
}  // namespace

DtnNode::DtnNode(BundleStore& store, const ContactModel& contacts, AckTimeout ack_timeout)
    : store_(store), contacts_(contacts), timer_(ack_timeout) {
  for (Bundle& b : store_.held()) held_.emplace(b.id, std::move(b));
  restore_state();
}

// Stored form: {"agent": <the agent's state>, "dtn": {...}}; "round_trips" and
// "link_silence" only with measured ack timeouts, so a fixed timer's state is as it always was.
void DtnNode::save_agent_state(const std::string& state) {
  nlohmann::json dtn{{"in_flight", timer_.save_flights()},
                     {"transmissions", transmissions_},
                     {"retransmissions", retransmissions_},
                     {"lost", lost_},
                     {"duplicates", duplicates_},
                     {"expired", expired_},
                     {"peak_held", std::max<std::uint64_t>(peak_before_, store_.stats().peak_held)}};
  if (!timer_.links().empty()) dtn["round_trips"] = timer_.save_links();
  if (timer_.any_silence()) dtn["link_silence"] = timer_.save_silence();
  if (!rejections_.empty()) dtn["rejections"] = rejections_;
  store_.save_agent_state("{\"agent\":" + state + ",\"dtn\":" + dtn.dump() + "}");
  agent_state_ = state;
}

void DtnNode::restore_state() {
  const std::optional<std::string> saved = store_.agent_state();
  if (!saved) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(*saved);
    const nlohmann::json& dtn = j.at("dtn");
    const auto links = dtn.find("round_trips");
    const auto silence = dtn.find("link_silence");
    timer_.restore(dtn.at("in_flight"), links == dtn.end() ? nullptr : &*links,
                   silence == dtn.end() ? nullptr : &*silence);
    transmissions_ = dtn.at("transmissions").get<std::uint64_t>();
    retransmissions_ = dtn.at("retransmissions").get<std::uint64_t>();
    lost_ = dtn.at("lost").get<std::uint64_t>();
    duplicates_ = dtn.at("duplicates").get<std::uint64_t>();
    expired_ = dtn.at("expired").get<std::uint64_t>();
    peak_before_ = dtn.at("peak_held").get<std::uint64_t>();
    if (const auto r = dtn.find("rejections"); r != dtn.end()) rejections_ = r->get<Rejections>();
    agent_state_ = j.at("agent").dump();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("saved hop state in the store is unreadable (") + e.what() + ")");
  }
}

void DtnNode::begin_step(std::uint64_t step, double now) {
  step_ = step;
  now_ = now;
  batch_.emplace(store_);
  for (const Bundle& b : store_.expire(now)) {
    held_.erase(b.id);
    timer_.forget(b.id);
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
    if (check_) {
      if (std::optional<std::string> reason = check_(envelope, b, now_)) {
        reject(*reason);
        return std::nullopt;
      }
    }
    // Ack duplicates too: the sender evidently missed our earlier ack.
    acks_owed_[envelope.from].push_back(b.id);
    if (!store_.put(b)) {
      ++duplicates_;
      // The first copy stays; another content under its id is counted.
      if (const auto held = held_.find(b.id); held != held_.end() && !(held->second == b)) {
        reject(rejection::kConflict);
      }
      return std::nullopt;
    }
    held_.emplace(b.id, b);
    return b;
  }
  if (const auto* ack = std::get_if<CustodyAck>(&envelope.payload)) take_ack(envelope, *ack);
  return std::nullopt;
}

// An ack for a bundle we hold but never sent to its sender is forged (or
// from a confused peer): releasing it would lose the bundle. An ack for one
// we no longer hold is a late copy of an earlier ack and changes nothing.
void DtnNode::take_ack(const Envelope& envelope, const CustodyAck& ack) {
  bool forged = false;
  for (const BundleId& id : ack.ids) {
    if (!timer_.in_flight_to(id, envelope.from)) {
      forged = forged || held_.count(id) != 0;
      continue;
    }
    if (held_.erase(id) != 0) store_.release(id);
    timer_.acknowledge(id, step_);
  }
  if (forged) reject(rejection::kForgedAck);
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

void DtnNode::forward(Outbox& out, const std::string& next_hop, const LinkSpec& link, std::uint64_t step,
                      double t) {
  for (const auto& [id, bundle] : held_) {
    if (timer_.in_flight(id) && !timer_.due(id, step)) continue;
    if (timer_.transmit(id, next_hop, step)) ++retransmissions_;
    ++transmissions_;
    if (contacts_.lost(link, out.self(), next_hop, bundle_key(id), step)) {
      ++lost_;
      continue;
    }
    out.send(next_hop, t, BundleTransfer{bundle});
  }
}

void DtnNode::consume(const BundleId& id) {
  if (held_.erase(id) != 0) store_.release(id);
  timer_.forget(id);
}

bool DtnNode::has_due(std::uint64_t step) const {
  if (held_.size() > timer_.size()) return true;
  return timer_.any_due(step);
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

std::uint64_t DtnNode::next_timeout_step() const { return timer_.next_due_step(); }

void DtnNode::add_counters(AgentCounters& c) const {
  c.held = held_.size();
  c.peak_held = std::max<std::uint64_t>(peak_before_, store_.stats().peak_held);
  c.transmissions = transmissions_;
  c.retransmissions = retransmissions_;
  c.lost_transmissions = lost_;
  c.duplicates_dropped = duplicates_;
  c.expired = expired_;
  c.rejections = rejections_;
  c.rejected = total(rejections_);
}

}  // namespace covernet::core
