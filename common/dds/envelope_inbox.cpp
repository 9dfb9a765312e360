#include "dds/envelope_inbox.hpp"

#include <algorithm>

#include "dds/lockstep_agent_host.hpp"

namespace covernet::dds {

EnvelopeInbox::EnvelopeInbox(std::string me, std::uint64_t resumed_after)
    : me_(std::move(me)), resumed_after_(resumed_after) {}

EnvelopeInbox::Verdict EnvelopeInbox::accept(msg::Envelope&& e, const ParticipantKey& writer) {
  if (e.to() != me_) return Verdict::not_for_us;
  const bool before_restart = resumed_after_ != kReadyStep && e.step() < resumed_after_;
  if (before_restart || seen(e)) {
    ++stale_;
    return Verdict::stale;
  }
  const std::uint64_t step = e.step();
  Key key{e.from(), e.seq()};
  const EnvelopeDigest digest = envelope_digest(e);
  if (!vouched_for(step, key, digest)) {
    ++unvouched_;
    return Verdict::unvouched;
  }
  return add_candidate(pending_[step][std::move(key)], Candidate{digest, writer, std::move(e)});
}

// An older step than the newest consumed, or one of its seqs again, is a
// replay (a restarted writer's history, a restarted sender's last step).
bool EnvelopeInbox::seen(const msg::Envelope& e) const {
  const auto c = consumed_.find(e.from());
  if (c == consumed_.end()) return false;
  return e.step() < c->second.step || (e.step() == c->second.step && c->second.seqs.count(e.seq()) > 0);
}

// A step nobody vouched for yet (its tick has not come) takes any candidate.
bool EnvelopeInbox::vouched_for(std::uint64_t step, const Key& key, const EnvelopeDigest& digest) const {
  const auto v = vouched_.find(step);
  if (v == vouched_.end()) return true;
  const auto it = v->second.find(key);
  return it != v->second.end() && it->second == digest;
}

// The same bytes again are a copy (a writer's history replayed to a new
// reader, a restarted sender publishing again). A real writer sends a
// (sender, seq) once, so a writer's second, different candidate is forged.
EnvelopeInbox::Verdict EnvelopeInbox::add_candidate(Candidates& held, Candidate&& c) {
  for (const Candidate& h : held) {
    if (h.digest == c.digest) {
      ++stale_;
      return Verdict::stale;
    }
  }
  const bool writer_has_one =
      std::any_of(held.begin(), held.end(), [&c](const Candidate& h) { return h.writer == c.writer; });
  if (!writer_has_one && held.size() >= kMaxCandidates && proven(c)) {
    // The established sender's participant: one of the others gives way.
    held.pop_back();
    ++overflowed_;
    ++unvouched_;
  } else if (writer_has_one || held.size() >= kMaxCandidates) {
    if (!writer_has_one) ++overflowed_;
    ++unvouched_;
    return Verdict::unvouched;
  }
  held.push_back(std::move(c));
  return Verdict::held;
}

bool EnvelopeInbox::proven(const Candidate& c) const {
  const auto it = proven_writer_.find(c.envelope.from());
  return it != proven_writer_.end() && it->second == c.writer;
}

void EnvelopeInbox::vouch(std::uint64_t step, const std::vector<msg::VouchedEnvelope>& vouched) {
  std::map<Key, EnvelopeDigest>& v = vouched_[step];
  v.clear();
  for (const msg::VouchedEnvelope& e : vouched) v[Key{e.from(), e.seq()}] = e.sha256();
  const auto pending = pending_.find(step);
  if (pending == pending_.end()) return;
  for (auto it = pending->second.begin(); it != pending->second.end();) {
    Candidates& held = it->second;
    const std::size_t before = held.size();
    std::erase_if(held, [&](const Candidate& c) { return !vouched_for(step, it->first, c.digest); });
    unvouched_ += before - held.size();
    it = held.empty() ? pending->second.erase(it) : std::next(it);
  }
}

std::size_t EnvelopeInbox::missing(std::uint64_t step) const {
  const auto v = vouched_.find(step);
  if (v == vouched_.end()) return 0;
  const auto pending = pending_.find(step);
  std::size_t n = 0;
  for (const auto& [key, digest] : v->second) {
    if (pending == pending_.end() || !pending->second.count(key)) ++n;
  }
  return n;
}

std::size_t EnvelopeInbox::held(std::uint64_t step) const {
  const auto it = pending_.find(step);
  return it == pending_.end() ? 0 : it->second.size();
}

// After vouch() a vouched pair holds only its one matching candidate; an
// unvouched step keeps the first to arrive, and the later ones were copies.
void EnvelopeInbox::consume(std::map<Key, Candidates>& envelopes, std::vector<msg::Envelope>& into) {
  for (auto& [key, held] : envelopes) {
    msg::Envelope& e = held.front().envelope;
    Consumed& c = consumed_[e.from()];
    if (e.step() != c.step) c = Consumed{e.step(), {}};
    c.seqs.insert(e.seq());
    stale_ += held.size() - 1;
    into.push_back(std::move(e));
  }
}

std::vector<msg::Envelope> EnvelopeInbox::take_step(std::uint64_t step) {
  std::vector<msg::Envelope> taken;
  if (const auto it = pending_.find(step); it != pending_.end()) {
    if (vouched_.contains(step)) {
      for (const auto& [key, held] : it->second) proven_writer_[key.first] = held.front().writer;
    }
    consume(it->second, taken);
    pending_.erase(it);
  }
  vouched_.erase(step);
  return taken;
}

std::vector<msg::Envelope> EnvelopeInbox::take_before(std::uint64_t step) {
  std::vector<msg::Envelope> taken;
  for (auto it = pending_.begin(); it != pending_.end() && it->first < step;) {
    consume(it->second, taken);
    it = pending_.erase(it);
  }
  vouched_.erase(vouched_.begin(), vouched_.lower_bound(step));
  return taken;
}

void EnvelopeInbox::drop_up_to(std::uint64_t step) {
  for (auto it = pending_.begin(); it != pending_.end() && it->first <= step;) {
    for (const auto& [key, held] : it->second) stale_ += held.size();
    it = pending_.erase(it);
  }
  vouched_.erase(vouched_.begin(), vouched_.upper_bound(step));
}

}  // namespace covernet::dds
