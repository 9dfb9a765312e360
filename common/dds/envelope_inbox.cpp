#include "dds/envelope_inbox.hpp"

#include "dds/lockstep_agent_host.hpp"

namespace covernet::dds {

EnvelopeInbox::EnvelopeInbox(std::string me, std::uint64_t resumed_after)
    : me_(std::move(me)), resumed_after_(resumed_after) {}

EnvelopeInbox::Verdict EnvelopeInbox::accept(msg::Envelope&& e) {
  if (e.to() != me_) return Verdict::not_for_us;
  const bool before_restart = resumed_after_ != kReadyStep && e.step() < resumed_after_;
  if (before_restart || seen(e)) {
    ++stale_;
    return Verdict::stale;
  }
  const std::uint64_t step = e.step();
  Key key{e.from(), e.seq()};
  if (!pending_[step].emplace(std::move(key), std::move(e)).second) {
    ++stale_;
    return Verdict::stale;
  }
  return Verdict::held;
}

// An older step than the newest consumed, or one of its seqs again, is a
// replay (a restarted writer's history, a restarted sender's last step).
bool EnvelopeInbox::seen(const msg::Envelope& e) const {
  const auto c = consumed_.find(e.from());
  if (c == consumed_.end()) return false;
  return e.step() < c->second.step || (e.step() == c->second.step && c->second.seqs.count(e.seq()) > 0);
}

std::size_t EnvelopeInbox::held(std::uint64_t step) const {
  const auto it = pending_.find(step);
  return it == pending_.end() ? 0 : it->second.size();
}

void EnvelopeInbox::consume(std::map<Key, msg::Envelope>& envelopes, std::vector<msg::Envelope>& into) {
  for (auto& [key, e] : envelopes) {
    Consumed& c = consumed_[e.from()];
    if (e.step() != c.step) c = Consumed{e.step(), {}};
    c.seqs.insert(e.seq());
    into.push_back(std::move(e));
  }
}

std::vector<msg::Envelope> EnvelopeInbox::take_step(std::uint64_t step) {
  std::vector<msg::Envelope> taken;
  if (const auto it = pending_.find(step); it != pending_.end()) {
    consume(it->second, taken);
    pending_.erase(it);
  }
  return taken;
}

std::vector<msg::Envelope> EnvelopeInbox::take_before(std::uint64_t step) {
  std::vector<msg::Envelope> taken;
  for (auto it = pending_.begin(); it != pending_.end() && it->first < step;) {
    consume(it->second, taken);
    it = pending_.erase(it);
  }
  return taken;
}

void EnvelopeInbox::drop_up_to(std::uint64_t step) {
  for (auto it = pending_.begin(); it != pending_.end() && it->first <= step;) {
    stale_ += it->second.size();
    it = pending_.erase(it);
  }
}

}  // namespace covernet::dds
