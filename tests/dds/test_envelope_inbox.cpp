// The agent host's inbox bookkeeping, without a bus: which envelopes a step
// consumes, and which are replays to drop.

#include "dds/envelope_inbox.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dds/lockstep_agent_host.hpp"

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

}  // namespace
