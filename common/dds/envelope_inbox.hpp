#pragma once
// The envelopes addressed to one agent host, held by the step they were sent
// in until the host consumes that step; each is taken once by (sender, seq),
// and a replay of what this agent (or its predecessor) consumed is dropped.
// In lockstep the clock vouches for each envelope of a step by its digest
// (dds/envelope_digest.hpp): until then a (sender, seq) may hold a few
// candidates, and the step takes the one the clock vouched for.

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "covernet.h"
#include "dds/envelope_digest.hpp"
#include "dds/participant_key.hpp"

namespace covernet::dds {

class EnvelopeInbox {
 public:
  enum class Verdict { held, not_for_us, stale, unvouched };
  // Candidates one (sender, seq) holds before its step is vouched for: one
  // per writing participant, so a single rogue participant cannot fill them.
  // When they are full, a candidate of the participant whose envelope the
  // clock last vouched for under that sender still gets in (it takes the place
  // of another's), so rogues running several participants cannot shut out an
  // established sender.
  static constexpr std::size_t kMaxCandidates = 4;

  // resumed_after: the last step our predecessor committed (kReadyStep if none);
  // it consumed everything sent before that step.
  EnvelopeInbox(std::string me, std::uint64_t resumed_after);

  // The one place a sample from the bus is accepted or turned away. writer:
  // the participant that wrote it (a (sender, seq) keeps one candidate of each).
  Verdict accept(msg::Envelope&& e, const ParticipantKey& writer = {});
  // Lockstep: exactly these envelopes of `step` are to be taken (the tick's
  // `vouched`, replacing an earlier vouching of the step); every other
  // candidate of the step, held or arriving later, is dropped as unvouched.
  void vouch(std::uint64_t step, const std::vector<msg::VouchedEnvelope>& vouched);
  // Vouched envelopes of `step` not held yet.
  std::size_t missing(std::uint64_t step) const;
  // (sender, seq) pairs of `step` with a candidate held.
  std::size_t held(std::uint64_t step) const;
  // Consumes, in (sender, seq) order, what was sent in `step`: the vouched
  // candidates if it was vouched for, else the first to arrive of each pair.
  std::vector<msg::Envelope> take_step(std::uint64_t step);
  // Consumes everything sent before `step`, oldest step first (real time:
  // nothing is vouched, the first candidate of each pair wins).
  std::vector<msg::Envelope> take_before(std::uint64_t step);
  // Drops what was sent in `step` or earlier and is still held: replays from
  // before a restart, since a step consumes its predecessor's envelopes.
  void drop_up_to(std::uint64_t step);
  std::uint64_t stale() const { return stale_; }
  // Candidates dropped as forged: not vouched for, another digest than the
  // vouched one, a second one of a writer, or over kMaxCandidates.
  std::uint64_t unvouched() const { return unvouched_; }
  // Of those, the ones turned away because kMaxCandidates were held.
  std::uint64_t overflowed() const { return overflowed_; }

 private:
  using Key = std::pair<std::string, std::uint64_t>;
  struct Candidate {
    EnvelopeDigest digest;
    ParticipantKey writer;
    msg::Envelope envelope;
  };
  using Candidates = std::vector<Candidate>;
  // Per sender, the newest step we consumed envelopes of and their seqs.
  struct Consumed {
    std::uint64_t step = 0;
    std::set<std::uint64_t> seqs;
  };
  bool seen(const msg::Envelope& e) const;
  bool vouched_for(std::uint64_t step, const Key& key, const EnvelopeDigest& digest) const;
  Verdict add_candidate(Candidates& held, Candidate&& c);
  bool proven(const Candidate& c) const;
  void consume(std::map<Key, Candidates>& envelopes, std::vector<msg::Envelope>& into);

  std::string me_;
  std::uint64_t resumed_after_;
  // Those of later steps arrive early when a peer runs ahead.
  std::map<std::uint64_t, std::map<Key, Candidates>> pending_;
  std::map<std::uint64_t, std::map<Key, EnvelopeDigest>> vouched_;
  std::map<std::string, Consumed> consumed_;
  // Per sender, the participant that wrote the envelope the clock last vouched for.
  std::map<std::string, ParticipantKey> proven_writer_;
  std::uint64_t stale_ = 0;
  std::uint64_t unvouched_ = 0;
  std::uint64_t overflowed_ = 0;
};

}  // namespace covernet::dds
