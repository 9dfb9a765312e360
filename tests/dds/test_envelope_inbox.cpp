// The agent host's inbox bookkeeping, without a bus: which envelopes a step
// consumes, which are replays to drop, and which forgeries the clock's
// vouching turns away.

#include "dds/envelope_inbox.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dds/cdr_bytes.hpp"
#include "dds/envelope_digest.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant_key.hpp"

namespace dds = covernet::dds;
namespace msg = covernet::msg;

namespace {

msg::Envelope envelope(const std::string& from, const std::string& to, std::uint64_t step,
                       std::uint64_t seq) {
  msg::Envelope e;
  e.from(from);
  e.to(to);
  e.step(step);
  e.seq(seq);
  return e;
}

using Verdict = dds::EnvelopeInbox::Verdict;

std::vector<std::uint64_t> seqs_of(const std::vector<msg::Envelope>& envelopes) {
  std::vector<std::uint64_t> seqs;
  for (const msg::Envelope& e : envelopes) seqs.push_back(e.seq());
  return seqs;
}

TEST(EnvelopeInbox, HoldsOnlyWhatIsAddressedToItByStep) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 4, 1)), Verdict::held);
  EXPECT_EQ(inbox.accept(envelope("sn0", "gateway", 4, 2)), Verdict::not_for_us);
  EXPECT_EQ(inbox.accept(envelope("sn1", "gn", 5, 1)), Verdict::held) << "a peer running ahead";
  EXPECT_EQ(inbox.held(4), 1u);
  EXPECT_EQ(inbox.held(5), 1u);
  EXPECT_EQ(inbox.stale(), 0u) << "envelopes for others are not ours to count";
}

TEST(EnvelopeInbox, TakesAStepInSenderAndSequenceOrderWhateverTheArrivalOrder) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(envelope("sn1", "gn", 3, 2));
  inbox.accept(envelope("sn0", "gn", 3, 9));
  inbox.accept(envelope("sn1", "gn", 3, 1));
  const std::vector<msg::Envelope> taken = inbox.take_step(3);
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(taken[0].from(), "sn0");
  EXPECT_EQ(seqs_of(taken), (std::vector<std::uint64_t>{9, 1, 2}));
  EXPECT_EQ(inbox.held(3), 0u);
}

TEST(EnvelopeInbox, ADuplicateOrAReplayOfAConsumedStepIsStale) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(envelope("sn0", "gn", 3, 1));
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 3, 1)), Verdict::stale) << "held twice";
  inbox.take_step(3);
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 3, 1)), Verdict::stale) << "consumed already";
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 2, 7)), Verdict::stale) << "older than what was consumed";
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 3, 2)), Verdict::held) << "a new seq of the consumed step";
  EXPECT_EQ(inbox.accept(envelope("sn1", "gn", 2, 1)), Verdict::held) << "replay detection is per sender";
  EXPECT_EQ(inbox.stale(), 3u);
}

TEST(EnvelopeInbox, AfterARestartWhatWasSentBeforeTheResumedStepIsStale) {
  dds::EnvelopeInbox inbox("gn", 10);
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 9, 1)), Verdict::stale);
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 10, 1)), Verdict::held)
      << "the step the predecessor finished last feeds the next one";
  EXPECT_EQ(inbox.stale(), 1u);
}

TEST(EnvelopeInbox, RealTimeTakesEveryEarlierStepOldestFirst) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(envelope("sn0", "gn", 6, 3));
  inbox.accept(envelope("sn0", "gn", 4, 1));
  inbox.accept(envelope("sn0", "gn", 7, 4));
  EXPECT_EQ(seqs_of(inbox.take_before(7)), (std::vector<std::uint64_t>{1, 3}));
  EXPECT_EQ(inbox.held(7), 1u);
}

TEST(EnvelopeInbox, DroppingUpToAStepCountsWhatWasStillHeld) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(envelope("sn0", "gn", 2, 1));
  inbox.accept(envelope("sn1", "gn", 3, 1));
  inbox.accept(envelope("sn1", "gn", 4, 1));
  inbox.drop_up_to(3);
  EXPECT_EQ(inbox.stale(), 2u);
  EXPECT_EQ(inbox.held(4), 1u);
}

// Vouching (docs/security.md#envelopes-vouched-by-the-clock): a forged
// envelope under a real (sender, seq), from another participant announcing
// the sender's name, differs from the real one only in its content.
msg::Envelope real_envelope(std::uint64_t seq) {
  msg::Envelope e = envelope("sn0", "gn", 3, seq);
  e.sent_at(1.5);
  return e;
}

msg::Envelope forged_envelope(std::uint64_t seq, double sent_at = 99.0) {
  msg::Envelope e = real_envelope(seq);
  e.sent_at(sent_at);
  return e;
}

msg::VouchedEnvelope vouch_for(const msg::Envelope& e) {
  msg::VouchedEnvelope v;
  v.from(e.from());
  v.seq(e.seq());
  v.sha256(dds::envelope_digest(e));
  return v;
}

dds::ParticipantKey writer(std::uint8_t n) {
  dds::ParticipantKey k{};
  k.back() = n;
  return k;
}

const dds::ParticipantKey kRealWriter = writer(1);

TEST(EnvelopeDigest, IsTheSameForTheSameEnvelopeAndDiffersWithAnyField) {
  const msg::Envelope e = real_envelope(4);
  EXPECT_EQ(dds::envelope_digest(e), dds::envelope_digest(msg::Envelope(e)));
  EXPECT_NE(dds::envelope_digest(e), dds::envelope_digest(forged_envelope(4)));
  EXPECT_NE(dds::envelope_digest(e), dds::envelope_digest(real_envelope(5)));
}

// The receiver digests the envelope DDS decoded, the sender the bytes it
// encoded: the same for every body kind (a union) and content.
TEST(EnvelopeDigest, OfTheDecodedEnvelopeIsThatOfTheSendersBytes) {
  msg::Envelope e = real_envelope(4);
  msg::Bundle b;
  b.origin("sn3");
  b.seq(17);
  b.destination("ground_station");
  b.created(12.25);
  b.lifetime(1e9);
  msg::SensingReport r;
  r.header().source("sn3");
  r.position().x(64.0);
  b.payload().report(r);
  e.body().bundle(b);
  msg::Envelope ack = real_envelope(5);
  msg::CustodyAck a;
  a.bundles().resize(3);
  ack.body().ack(a);
  for (const msg::Envelope& sent : {e, ack, real_envelope(6)}) {
    const std::string bytes = dds::to_cdr_bytes(sent);
    EXPECT_EQ(dds::envelope_digest(dds::from_cdr_bytes<msg::Envelope>(bytes)), dds::digest_of_cdr(bytes));
  }
}

TEST(EnvelopeInbox, AForgeryBeforeTheRealEnvelopeIsDroppedOnceTheStepIsVouchedFor) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  EXPECT_EQ(inbox.accept(forged_envelope(1), writer(9)), Verdict::held) << "not vouched for yet: a candidate";
  EXPECT_EQ(inbox.accept(real_envelope(1), kRealWriter), Verdict::held);
  EXPECT_EQ(inbox.held(3), 1u) << "one (sender, seq), two candidates";
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  EXPECT_EQ(inbox.missing(3), 0u);
  EXPECT_EQ(inbox.unvouched(), 1u);
  const std::vector<msg::Envelope> taken = inbox.take_step(3);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 1.5) << "the real envelope, not the one that came first";
}

TEST(EnvelopeInbox, AForgeryAfterTheVouchingIsDroppedOnArrival) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  EXPECT_EQ(inbox.missing(3), 1u);
  EXPECT_EQ(inbox.accept(forged_envelope(1), writer(9)), Verdict::unvouched);
  EXPECT_EQ(inbox.missing(3), 1u) << "a forgery is no substitute for the real one";
  EXPECT_EQ(inbox.accept(envelope("sn0", "gn", 3, 2), writer(9)), Verdict::unvouched)
      << "a seq nobody vouched for";
  EXPECT_EQ(inbox.accept(real_envelope(1), kRealWriter), Verdict::held);
  EXPECT_EQ(inbox.missing(3), 0u);
  EXPECT_EQ(inbox.accept(forged_envelope(1, 7.0), writer(8)), Verdict::unvouched) << "after the real one";
  EXPECT_EQ(inbox.unvouched(), 3u);
  ASSERT_EQ(inbox.take_step(3).size(), 1u);
}

TEST(EnvelopeInbox, AForgeryAfterTheRealEnvelopeLosesToo) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(real_envelope(1), kRealWriter);
  inbox.accept(forged_envelope(1), writer(9));
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  const std::vector<msg::Envelope> taken = inbox.take_step(3);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 1.5);
  EXPECT_EQ(inbox.unvouched(), 1u);
}

TEST(EnvelopeInbox, TwoForgeriesAndTheRealOneYieldTheRealOne) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(forged_envelope(1, 10.0), writer(8));
  inbox.accept(forged_envelope(1, 20.0), writer(9));
  inbox.accept(real_envelope(1), kRealWriter);
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  const std::vector<msg::Envelope> taken = inbox.take_step(3);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 1.5);
  EXPECT_EQ(inbox.unvouched(), 2u);
  EXPECT_EQ(inbox.stale(), 0u);
}

TEST(EnvelopeInbox, AVouchedEnvelopeWhoseDigestMatchesNoCandidateIsStillMissing) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(forged_envelope(1), writer(9));
  inbox.accept(real_envelope(2), kRealWriter);
  inbox.vouch(3, {vouch_for(real_envelope(1)), vouch_for(real_envelope(2))});
  EXPECT_EQ(inbox.missing(3), 1u) << "seq 1 is held only under another digest";
  EXPECT_EQ(inbox.held(3), 1u);
  EXPECT_EQ(inbox.unvouched(), 1u);
  inbox.accept(real_envelope(1), kRealWriter);
  EXPECT_EQ(inbox.missing(3), 0u);
  EXPECT_EQ(seqs_of(inbox.take_step(3)), (std::vector<std::uint64_t>{1, 2}));
}

TEST(EnvelopeInbox, AStepVouchedForWithNothingTakesNothing) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(forged_envelope(1), writer(9));
  inbox.vouch(3, {});
  EXPECT_EQ(inbox.held(3), 0u);
  EXPECT_EQ(inbox.accept(forged_envelope(2), writer(9)), Verdict::unvouched);
  EXPECT_TRUE(inbox.take_step(3).empty());
  EXPECT_EQ(inbox.unvouched(), 2u);
}

TEST(EnvelopeInbox, ACopyOfACandidateIsStaleAndAWritersSecondVersionForged) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  EXPECT_EQ(inbox.accept(real_envelope(1), kRealWriter), Verdict::held);
  EXPECT_EQ(inbox.accept(real_envelope(1), writer(2)), Verdict::stale)
      << "a restarted sender publishing again";
  EXPECT_EQ(inbox.accept(forged_envelope(1), writer(9)), Verdict::held);
  EXPECT_EQ(inbox.accept(forged_envelope(1, 7.0), writer(9)), Verdict::unvouched)
      << "one writer sends a (sender, seq) once";
  EXPECT_EQ(inbox.stale(), 1u);
  EXPECT_EQ(inbox.unvouched(), 1u);
  EXPECT_EQ(inbox.overflowed(), 0u);
}

TEST(EnvelopeInbox, CandidatesOverTheCapAreCountedAndTheVouchedOneWinsIfHeld) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  ASSERT_EQ(inbox.accept(real_envelope(1), kRealWriter), Verdict::held);
  for (std::uint8_t w = 0; w < dds::EnvelopeInbox::kMaxCandidates + 2; ++w) {
    inbox.accept(forged_envelope(1, 10.0 + w), writer(static_cast<std::uint8_t>(100 + w)));
  }
  EXPECT_EQ(inbox.overflowed(), 3u) << "the real one and 3 forgeries fill the 4 places";
  EXPECT_EQ(inbox.unvouched(), 3u);
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  EXPECT_EQ(inbox.unvouched(), dds::EnvelopeInbox::kMaxCandidates + 2);
  const std::vector<msg::Envelope> taken = inbox.take_step(3);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 1.5);
}

TEST(EnvelopeInbox, AFullSetOfForgeriesCannotShutOutTheParticipantTheClockVouchedForBefore) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(real_envelope(1), kRealWriter);
  inbox.vouch(3, {vouch_for(real_envelope(1))});
  ASSERT_EQ(inbox.take_step(3).size(), 1u);
  // Step 4: rogues on kMaxCandidates participants get in first.
  msg::Envelope next = real_envelope(2);
  next.step(4);
  for (std::uint8_t w = 0; w < dds::EnvelopeInbox::kMaxCandidates; ++w) {
    msg::Envelope forged = next;
    forged.sent_at(50.0 + w);
    ASSERT_EQ(inbox.accept(std::move(forged), writer(static_cast<std::uint8_t>(100 + w))), Verdict::held);
  }
  msg::Envelope late_forgery = next;
  late_forgery.sent_at(77.0);
  EXPECT_EQ(inbox.accept(std::move(late_forgery), writer(120)), Verdict::unvouched);
  EXPECT_EQ(inbox.accept(msg::Envelope(next), kRealWriter), Verdict::held) << "the proven writer gets in";
  inbox.vouch(4, {vouch_for(next)});
  EXPECT_EQ(inbox.missing(4), 0u);
  const std::vector<msg::Envelope> taken = inbox.take_step(4);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 1.5);
}

TEST(EnvelopeInbox, RealTimeHasNoVouchingAndTakesTheFirstCandidate) {
  dds::EnvelopeInbox inbox("gn", dds::kReadyStep);
  inbox.accept(forged_envelope(1), writer(9));
  inbox.accept(real_envelope(1), kRealWriter);
  const std::vector<msg::Envelope> taken = inbox.take_before(4);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sent_at(), 99.0) << "the documented residual of real-time mode";
  EXPECT_EQ(inbox.stale(), 1u);
}

}  // namespace
