// The emulated link: range and outage rule at step boundaries, and the seeded,
// order-independent loss draw that lets `sim` and `run` lose the same packets.
#include "core/dtn/contact_model.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

using namespace covernet::core;

namespace {
LinkSpec ranged(double range, double loss = 0.0) {
  LinkSpec l;
  l.range = range;
  l.loss = loss;
  return l;
}
}  // namespace

TEST(ContactModel, RangeTestIsInclusive) {
  const LinkSpec link = ranged(100.0);
  const Vec3 a{0.0, 0.0, 0.0};
  EXPECT_TRUE(ContactModel::up(link, 0.0, a, Vec3{100.0, 0.0, 0.0}));  // d == range
  EXPECT_TRUE(ContactModel::up(link, 0.0, a, Vec3{60.0, 80.0, 0.0}));  // 3-4-5: d == 100
  EXPECT_FALSE(ContactModel::up(link, 0.0, a, Vec3{100.001, 0.0, 0.0}));
  EXPECT_FALSE(ContactModel::up(link, 0.0, a, Vec3{0.0, 0.0, 100.5}));  // z counts too
  EXPECT_TRUE(ContactModel::up(link, 0.0, a, a));
}

TEST(ContactModel, InfiniteRangeIsAlwaysUpOutsideOutages) {
  const LinkSpec link;  // default: infinite range
  EXPECT_TRUE(ContactModel::up(link, 5.0, Vec3{0, 0, 0}, Vec3{1e12, -1e12, 0}));
}

TEST(ContactModel, OutageWindowsAreHalfOpen) {
  LinkSpec link = ranged(100.0);
  link.outages = {{10.0, 20.0}, {30.0, 30.5}};
  const Vec3 a{0, 0, 0};
  const Vec3 b{50, 0, 0};
  EXPECT_FALSE(ContactModel::in_outage(link, 9.999));
  EXPECT_TRUE(ContactModel::in_outage(link, 10.0));  // start is inside
  EXPECT_TRUE(ContactModel::in_outage(link, 19.999));
  EXPECT_FALSE(ContactModel::in_outage(link, 20.0));  // end is outside
  EXPECT_TRUE(ContactModel::in_outage(link, 30.0));
  EXPECT_FALSE(ContactModel::in_outage(link, 30.5));
  EXPECT_TRUE(ContactModel::up(link, 9.5, a, b));
  EXPECT_FALSE(ContactModel::up(link, 10.0, a, b));
  EXPECT_FALSE(ContactModel::up(link, 15.0, a, a));  // in range but in an outage
  EXPECT_TRUE(ContactModel::up(link, 20.0, a, b));
}

TEST(ContactModel, FirstStepUp) {
  LinkSpec link;
  link.outages = {{10.0, 20.0}, {20.0, 21.0}};  // back to back: down over [10, 21)
  const double dt = 0.5;
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 0, 1000), 0u);
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 19, 1000), 19u);  // t = 9.5
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 20, 1000), 42u);  // t = 10 -> 21
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 41, 1000), 42u);
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 42, 1000), 42u);
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 20, 30), 30u);  // none before the limit
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 20, 20), 20u);
  link.outages = {{0.0, std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(ContactModel::first_step_up(link, dt, 3, 77), 77u);
}

TEST(ContactModel, LossIsDeterministicAndIndependentOfCallOrder) {
  const LinkSpec link = ranged(100.0, 0.5);
  const ContactModel a(42);
  const ContactModel b(42);
  std::vector<bool> forward;
  for (std::uint64_t k = 0; k < 200; ++k) forward.push_back(a.lost(link, "sn0", "gn0", k * 7919, k));
  // Another instance, asked in reverse order with other queries in between.
  std::vector<bool> backward(200);
  for (std::uint64_t k = 200; k-- > 0;) {
    (void)b.lost(link, "gn0", "gateway", k, k + 1);
    backward[k] = b.lost(link, "sn0", "gn0", k * 7919, k);
  }
  EXPECT_EQ(forward, backward);
  // Repeating the same question gives the same answer.
  for (std::uint64_t k = 0; k < 200; ++k) EXPECT_EQ(a.lost(link, "sn0", "gn0", k * 7919, k), forward[k]);
}

TEST(ContactModel, LossDiffersAcrossSeedsStepsAndLinks) {
  const LinkSpec link = ranged(100.0, 0.5);
  const ContactModel s1(1);
  const ContactModel s2(2);
  int seed_diff = 0;
  int step_diff = 0;
  int link_diff = 0;
  int dir_diff = 0;
  int to_diff = 0;
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    const auto key = static_cast<std::uint64_t>(k);
    const bool base = s1.lost(link, "sn0", "gn0", key, 10);
    seed_diff += base != s2.lost(link, "sn0", "gn0", key, 10);
    step_diff += base != s1.lost(link, "sn0", "gn0", key, 11);
    link_diff += base != s1.lost(link, "sn1", "gn0", key, 10);
    dir_diff += base != s1.lost(link, "gn0", "sn0", key, 10);
    to_diff += base != s1.lost(link, "sn0", "gateway", key, 10);
  }
  // Independent fair coins disagree about half the time.
  for (int d : {seed_diff, step_diff, link_diff, dir_diff, to_diff}) {
    EXPECT_GT(d, 400);
    EXPECT_LT(d, 600);
  }
  EXPECT_EQ(s1.seed(), 1u);
}

TEST(ContactModel, LossFrequencyMatchesProbability) {
  const ContactModel contacts(12345);
  for (double p : {0.05, 0.3, 0.7}) {
    const LinkSpec link = ranged(100.0, p);
    int lost = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      // Keys vary over both the message and the step, like retransmissions do.
      lost += contacts.lost(link, "gn0", "gateway", static_cast<std::uint64_t>(i % 200),
                            static_cast<std::uint64_t>(i / 200))
                  ? 1
                  : 0;
    }
    EXPECT_NEAR(static_cast<double>(lost) / n, p, 0.02) << "p = " << p;
  }
}

TEST(ContactModel, LossZeroAndOneAreExact) {
  const ContactModel contacts(7);
  const LinkSpec never = ranged(1.0, 0.0);
  const LinkSpec always = ranged(1.0, 1.0);
  for (std::uint64_t k = 0; k < 5000; ++k) {
    ASSERT_FALSE(contacts.lost(never, "a", "b", k, k * 3));
    ASSERT_TRUE(contacts.lost(always, "a", "b", k, k * 3));
  }
}

TEST(ContactModel, StableHashIsFnv1a) {
  // Published FNV-1a 64 test vectors: the hash must not vary by platform.
  EXPECT_EQ(stable_hash(""), 14695981039346656037ull);
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(stable_hash("foobar"), 0x85944171f73967e8ull);
  EXPECT_NE(mix64(0), mix64(1));
  EXPECT_EQ(mix64(12345), mix64(12345));
}
