#include "core/lockstep/transport_delay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace covernet::test {
namespace {

using core::TransportDelayModel;
using core::TransportImpairment;

TEST(TransportDelay, NoImpairmentNoDelay) {
  TransportDelayModel m(1);
  const auto d = m.delay("sn0>gn0", {}, 7, 500, 3.0);
  EXPECT_EQ(d.seconds, 0.0);
  EXPECT_EQ(d.repairs, 0u);
}

TEST(TransportDelay, RepairsAreGeometricWithTheLossRate) {
  TransportDelayModel m(42, 0.01);
  const TransportImpairment imp{0.3, 0.0};
  const int n = 20000;
  double repairs = 0;
  int delayed = 0;
  for (int i = 0; i < n; ++i) {
    const auto d = m.delay("sn0>gn0", imp, static_cast<std::uint64_t>(i), 100, 0.0);
    repairs += d.repairs;
    delayed += d.repairs > 0;
    EXPECT_DOUBLE_EQ(d.seconds, d.repairs * 0.01);
  }
  // P(at least one repair) = p; mean repairs = p / (1 - p).
  EXPECT_NEAR(static_cast<double>(delayed) / n, 0.3, 0.015);
  EXPECT_NEAR(repairs / n, 0.3 / 0.7, 0.03);
}

TEST(TransportDelay, SameSeedSameDraws) {
  TransportDelayModel a(5), b(5), c(6);
  int differ = 0;
  for (std::uint64_t k = 0; k < 200; ++k) {
    const auto da = a.delay("gn0>gateway", {0.5, 0.0}, k, 10, 0.0);
    EXPECT_EQ(da.repairs, b.delay("gn0>gateway", {0.5, 0.0}, k, 10, 0.0).repairs);
    differ += da.repairs != c.delay("gn0>gateway", {0.5, 0.0}, k, 10, 0.0).repairs;
  }
  EXPECT_GT(differ, 20) << "the seed does not change the draws";
}

TEST(TransportDelay, BandwidthQueuesEnvelopesOnTheirLink) {
  TransportDelayModel m(1);
  const TransportImpairment cap{0.0, 1000.0};  // 1000 B/s
  EXPECT_DOUBLE_EQ(m.delay("a>b", cap, 1, 500, 10.0).seconds, 0.5);
  // Sent at the same instant: waits for the first to be through.
  EXPECT_DOUBLE_EQ(m.delay("a>b", cap, 2, 500, 10.0).seconds, 1.0);
  // Another link has its own queue.
  EXPECT_DOUBLE_EQ(m.delay("b>a", cap, 3, 250, 10.0).seconds, 0.25);
  // Once the link is idle again, only its own size counts.
  EXPECT_NEAR(m.delay("a>b", cap, 4, 100, 20.0).seconds, 0.1, 1e-9);
}

TEST(TransportDelay, RejectsALossOutsideItsRange) {
  TransportDelayModel m(1);
  EXPECT_THROW(m.delay("a>b", {1.0, 0.0}, 1, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(m.delay("a>b", {-0.1, 0.0}, 1, 1, 0.0), std::invalid_argument);
}

TEST(TransportDelay, NearTotalLossIsBounded) {
  TransportDelayModel m(1, 0.01);
  const auto d = m.delay("a>b", {0.999999, 0.0}, 1, 1, 0.0);
  EXPECT_EQ(d.repairs, TransportDelayModel::kMaxRepairs);
}

}  // namespace
}  // namespace covernet::test
