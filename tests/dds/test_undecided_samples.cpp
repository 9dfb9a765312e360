// UndecidedSamples: a sample whose writer discovery has not reported yet is
// held, not dropped, and decided once the writer is known, after the time
// limit, when too many wait, or at the final drain.

#include "dds/detail/undecided_samples.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace dds = covernet::dds;
using Samples = dds::detail::UndecidedSamples<std::string>;
using namespace std::chrono_literals;

namespace {

// Plain mode's names as discovery reported them; `waited` records the
// lookups that would have blocked.
struct FakeCheck {
  std::map<dds::ParticipantKey, std::string> reported;
  mutable std::set<dds::ParticipantKey> waited;
  std::optional<bool> genuine_now(const std::string& claimed, const dds::ParticipantKey& writer) const {
    const auto it = reported.find(writer);
    if (it == reported.end()) return std::nullopt;
    return it->second == claimed;
  }
  bool genuine(const std::string& claimed, const dds::ParticipantKey& writer) const {
    waited.insert(writer);
    return genuine_now(claimed, writer).value_or(false);
  }
};

// A sample's text is its claimed sender.
const auto kClaimed = [](const std::string& s) { return s.substr(0, s.find('#')); };
const dds::ParticipantKey kSn2{2};
const dds::ParticipantKey kRogue{9};

}  // namespace

TEST(UndecidedSamples, HoldsAnUnreportedWritersSamplesUntilDiscoveryReportsIt) {
  Samples samples;
  FakeCheck check;
  const auto t0 = Samples::Clock::now();
  std::vector<std::string> fresh{"sn2#1", "sn2#2"};
  EXPECT_TRUE(samples.sort_out(fresh, {kSn2, kSn2}, check, kClaimed, false, t0).empty());
  EXPECT_EQ(samples.held(), 2u);
  check.reported[kSn2] = "sn2";
  std::vector<std::string> more{"sn2#3"};
  EXPECT_EQ(samples.sort_out(more, {kSn2}, check, kClaimed, false, t0 + 1s),
            (std::vector<std::string>{"sn2#1", "sn2#2", "sn2#3"}));
  EXPECT_EQ(samples.held(), 0u);
  EXPECT_TRUE(check.waited.empty()) << "nothing blocked the caller";
}

TEST(UndecidedSamples, DropsAnImpostorOnceItsNameIsKnown) {
  Samples samples;
  FakeCheck check;
  check.reported[kSn2] = "sn2";
  check.reported[kRogue] = "rogue";
  std::vector<std::string> fresh{"sn2#1", "sn2#forged", "sn2#2"};
  EXPECT_EQ(samples.sort_out(fresh, {kSn2, kRogue, kSn2}, check, kClaimed, false),
            (std::vector<std::string>{"sn2#1", "sn2#2"}));
  EXPECT_EQ(samples.held(), 0u);
}

TEST(UndecidedSamples, DecidesWithTheWaitingCheckAfterTheTimeLimitOrAtTheFinalDrain) {
  FakeCheck check;
  const auto t0 = Samples::Clock::now();
  Samples timed;
  std::vector<std::string> fresh{"sn2#1"};
  EXPECT_TRUE(timed.sort_out(fresh, {kSn2}, check, kClaimed, false, t0).empty());
  std::vector<std::string> none;
  EXPECT_TRUE(timed.sort_out(none, {}, check, kClaimed, false, t0 + Samples::kHoldFor).empty());
  EXPECT_EQ(timed.held(), 0u) << "never reported within the limit: dropped";
  EXPECT_TRUE(check.waited.contains(kSn2));

  Samples drained;
  std::vector<std::string> late{"sn2#1"};
  EXPECT_TRUE(drained.sort_out(late, {kSn2}, check, kClaimed, false, t0).empty());
  check.reported[kSn2] = "sn2";
  std::vector<std::string> nothing;
  EXPECT_EQ(drained.sort_out(nothing, {}, check, kClaimed, true, t0), (std::vector<std::string>{"sn2#1"}));
}

TEST(UndecidedSamples, TooManyWaitingAreDecidedAtOnce) {
  Samples samples;
  FakeCheck check;
  std::vector<std::string> flood(Samples::kMaxHeld + 1, "sn2#x");
  const std::vector<dds::ParticipantKey> writers(flood.size(), kRogue);
  EXPECT_TRUE(samples.sort_out(flood, writers, check, kClaimed, false).empty());
  EXPECT_EQ(samples.held(), 0u) << "a flood from an unreported writer is not kept";
}
